// Configuration samples on disk (FORMATS.md §4.2): `.joints` files (one value per degree of
// freedom, see mechanism.h's DofLayout) and `.links` files (the system variables of the
// generated LINKS/FLINKS system, in declaration order). One sample per line when written; read
// as a whitespace-separated stream cut into samples of the expected size.
#pragma once

#include <string>
#include <vector>

namespace cuik::kinematics {

/// Reads the samples of dimension values each from path. Throws InputError (with the line and
/// column of the offending token) on a non-number, or when the count is not a multiple of
/// dimension.
std::vector<std::vector<double>> ReadSamples(const std::string& path, int dimension);
/// Parses samples from text (file names error locations).
std::vector<std::vector<double>> ParseSamples(const std::string& text, const std::string& file,
                                              int dimension);
/// Writes samples one per line with %.12g precision (atomically).
void WriteSamples(const std::string& path, const std::vector<std::vector<double>>& samples);

}  // namespace cuik::kinematics
