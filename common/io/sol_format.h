// The `.sol` box-file format of the original (FORMATS.md §4.1): writing a solve result and
// reading the `{ n name[lo,hi] ... }` groups back.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "interval/box.h"
#include "param/params.h"
#include "solve/solve_result.h"
#include "system/system.h"

namespace cuik {

struct PreparedSystem;

/// Everything a `.sol` file reports. All references must outlive the call.
struct SolReport {
  const System* original = nullptr;          ///< the system as parsed
  const PreparedSystem* prepared = nullptr;  ///< its prepared form (maps boxes back)
  const Params* params = nullptr;            ///< parameters in force
  const SolveResult* result = nullptr;       ///< solutions and statistics
  uint64_t seed = 0;                         ///< random seed
  std::string input_name;                    ///< the `.cuik` path as given
};

/// One solution box mapped to the original variables, with its diagnostics.
struct ReportedBox {
  Box box;                 ///< over ReportedVariables(original)
  double error = 0;        ///< Euclidean norm of the original equalities' residuals at the centre
  double criterion = 0;    ///< MIN criterion at the centre (kMinimize only)
  bool verified = false;   ///< `<S>`
  bool lp_error = false;   ///< `E`
  double seconds = 0;      ///< time found
};

/// Indices of the original variables a `.sol` reports: system, secondary and cartesian ones.
std::vector<int> ReportedVariables(const System& original);
/// Maps a solution to the original variables and computes its residual and criterion.
ReportedBox ReportBox(const System& original, const PreparedSystem& prepared, const SolutionBox& s);
/// The same, with ReportedVariables(original) computed once by the caller.
ReportedBox ReportBox(const System& original, const std::vector<int>& reported,
                      const PreparedSystem& prepared, const SolutionBox& s);

/// The whole `.sol` text (banner, parameters, echoed input, simplified system, boxes,
/// statistics).
std::string SolFileText(const SolReport& report);
/// Writes SolFileText(report) to out.
void WriteSolFile(const SolReport& report, std::ostream& out);
/// The box line `[E ]k (err:e[ min:m] tm:t):[<S> ]{ n name[lo,hi] ... }` (k is 1-based).
std::string FormatSolBoxLine(const System& original, const ReportedBox& box, int k);
/// Appends that line to out; reported is ReportedVariables(original).
void AppendSolBoxLine(std::string* out, const System& original, const std::vector<int>& reported,
                      const ReportedBox& box, int k);
/// An interval bound printed with 12 significant digits (printf's `%.12g`), rounded outward
/// (down for a lower bound).
std::string FormatBound(double x, bool lower);
/// Appends FormatBound(x, lower) to out.
void AppendBound(std::string* out, double x, bool lower);

/// A box read from a box file.
struct SolFileBox {
  Box box;                         ///< the intervals, in file order
  std::vector<std::string> names;  ///< names before each `[` ("" when absent)
  bool verified = false;           ///< the line carried `<S>`
};

/// Reads every `{ n ... }` group of a box file's text; text outside groups is ignored. Throws
/// InputError with the line and column of a malformed group.
std::vector<SolFileBox> ParseSolBoxes(const std::string& text, const std::string& file_name);
/// Reads a box file from disk.
std::vector<SolFileBox> ReadSolFile(const std::string& path);

}  // namespace cuik
