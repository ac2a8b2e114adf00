#include "prune/lp_basis.h"

namespace cuik {
namespace {

// Layout: varint rows, varint cols, varint (objective_col + 1), one byte minimise, then the row
// statuses and the column statuses, four to a byte, low bits first.
void PutVarint(uint64_t v, std::string& out) {
  while (v >= 0x80) {
    out.push_back(static_cast<char>(0x80 | (v & 0x7f)));
    v >>= 7;
  }
  out.push_back(static_cast<char>(v));
}

bool GetVarint(std::string_view& in, uint64_t& v) {
  v = 0;
  for (int shift = 0; shift < 64 && !in.empty(); shift += 7) {
    const uint8_t byte = static_cast<uint8_t>(in.front());
    in.remove_prefix(1);
    v |= static_cast<uint64_t>(byte & 0x7f) << shift;
    if (!(byte & 0x80)) return true;
  }
  return false;
}

}  // namespace

std::string LpBasis::Encode() const {
  std::string out;
  PutVarint(rows.size(), out);
  PutVarint(cols.size(), out);
  PutVarint(static_cast<uint64_t>(objective_col + 1), out);
  out.push_back(minimise ? 1 : 0);
  const size_t n = rows.size() + cols.size();
  const size_t start = out.size();
  out.resize(start + (n + 3) / 4, '\0');
  for (size_t i = 0; i < n; ++i) {
    const auto s = static_cast<uint8_t>(i < rows.size() ? rows[i] : cols[i - rows.size()]);
    out[start + i / 4] = static_cast<char>(static_cast<uint8_t>(out[start + i / 4]) | (s << (2 * (i % 4))));
  }
  return out;
}

bool LpBasis::Decode(std::string_view bytes, size_t expected_rows, size_t expected_cols) {
  uint64_t num_rows = 0, num_cols = 0, objective = 0;
  if (!GetVarint(bytes, num_rows) || !GetVarint(bytes, num_cols) || !GetVarint(bytes, objective))
    return false;
  if (num_rows != expected_rows || num_cols != expected_cols || objective > num_cols ||
      bytes.empty() || static_cast<uint8_t>(bytes.front()) > 1)
    return false;
  const bool min = bytes.front() == 1;
  bytes.remove_prefix(1);
  const size_t n = num_rows + num_cols;
  if (bytes.size() != (n + 3) / 4) return false;
  std::vector<BasisStatus> statuses(n);
  for (size_t i = 0; i < n; ++i) {
    const uint8_t s = (static_cast<uint8_t>(bytes[i / 4]) >> (2 * (i % 4))) & 3;
    if (s > static_cast<uint8_t>(BasisStatus::kAtUpper)) return false;
    statuses[i] = static_cast<BasisStatus>(s);
  }
  rows.assign(statuses.begin(), statuses.begin() + num_rows);
  cols.assign(statuses.begin() + num_rows, statuses.end());
  objective_col = static_cast<int>(objective) - 1;
  minimise = min;
  return true;
}

}  // namespace cuik
