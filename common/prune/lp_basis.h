// A simplex basis of the LP relaxation (prune/lp_rows.h) that travels with a search node, so
// that a child box's first LP starts from its parent's last optimum instead of the identity
// basis. It is named by relaxation row and structural column, not by GLPK's row numbers, because
// each box loads only the rows that constrain it (prune/lp_relaxation.cc). Encoded as bytes it
// goes with the node to workers, back to the coordinator and into the job store, so the LP path
// of a box, and so its result, stays the same whichever process or thread solves it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cuik {

/// Status of one row or column in a basis.
enum class BasisStatus : uint8_t {
  kBasic = 0,    ///< in the basis
  kAtLower = 1,  ///< non-basic at its lower bound (or fixed, or free: GLPK picks by bound type)
  kAtUpper = 2,  ///< non-basic at its upper bound
};

/// A basis with the objective it is optimal for.
struct LpBasis {
  std::vector<BasisStatus> rows;  ///< per relaxation row (rows not loaded count as basic)
  std::vector<BasisStatus> cols;  ///< per structural column (variables, then auxiliaries)
  int objective_col = -1;         ///< structural column of the objective it is optimal for
  bool minimise = true;           ///< the sense of that objective

  /// Compact bytes (2 bits per status), for SearchNode::lp_start.
  std::string Encode() const;
  /// Parses Encode's bytes; false (basis unchanged) on anything malformed, or when the row or
  /// column count is not the expected one (a node of another problem, or a hostile message).
  bool Decode(std::string_view bytes, size_t expected_rows, size_t expected_cols);
};

}  // namespace cuik
