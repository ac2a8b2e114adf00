#include "expr/cuik_keywords.h"

#include <array>
#include <cctype>

namespace cuik {

namespace {

constexpr std::string_view kKeywords[] = {
    "DEPTH", "FIRST",     "BREADTH", "MIN",     "INF",     "PI",  "SIN",   "COS",   "TAN",
    "COT",   "ACOS",      "ASIN",    "ATAN",    "ATAN2",   "EXP", "PWP",   "SQRT",  "ABS",
    "DIFF",  "PARAMETER", "PRINT",   "TR",      "TX",      "TY",  "TZ",    "TV",    "PA",
    "RX",    "RY",        "RZ",      "DRX",     "DRY",     "DRZ", "DPA_U", "DPA_V", "DDRX",
    "DDRY",  "DDRZ",      "DDPA_UU", "DDPA_UV", "DDPA_VV", "ID",  "ZE"};

constexpr std::array<std::string_view, 20> kMatrixFunctions = {
    "Tx",   "Ty",   "Tz", "Rx", "Ry", "Rz",    "dRx",   "dRy",     "dRz",     "ddRx",
    "ddRy", "ddRz", "Tr", "Tv", "Pa", "dPa_u", "dPa_v", "ddPa_uu", "ddPa_uv", "ddPa_vv"};

bool EqualIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) !=
        std::toupper(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

}  // namespace

bool IsCuikKeyword(std::string_view name) {
  const std::string upper = ToUpper(name);
  for (std::string_view k : kKeywords)
    if (k == upper) return true;
  return false;
}

bool IsMatrixFunction(const Token& token) {
  if (token.kind != TokenKind::kIdentifier) return false;
  for (std::string_view f : kMatrixFunctions)
    if (EqualIgnoringCase(f, token.text)) return true;
  return false;
}

std::string_view MatrixFunctionSpelling(std::string_view lower_name) {
  for (std::string_view f : kMatrixFunctions)
    if (EqualIgnoringCase(f, lower_name)) return f;
  return {};
}

}  // namespace cuik
