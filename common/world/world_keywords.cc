#include "world/world_keywords.h"

#include <algorithm>
#include <iterator>

#include "expr/lexer.h"

namespace cuik::world {

namespace {

// The original lexer's keyword list (readworld.l), plus INF and PWP, which Cuik's expressions
// know (a constant so named could never be referred to).
constexpr std::string_view kKeywords[] = {
    "ABS",       "ACCELERATION", "ACOS",        "ALL",        "ASIN",
    "ATAN",      "ATAN2",        "AVOID",       "BLACK",      "BLUE",
    "BODY",      "BOX",          "CHECK",       "COLOR",      "CONNECTED",
    "COS",       "COST",         "COT",         "CREVOLUTE",  "CYAN",
    "CYLINDER",  "CYLINDER_X",   "CYLINDER_Y",  "CYLINDER_Z", "C_CABLE",
    "C_LEG",     "C_SPRING",     "DAMPING",     "DECORATION", "EFFORT",
    "ELLIPSOID", "EQFILE",       "EXP",         "FIX",        "FORCE",
    "FRAME",     "FRICTION",     "GRANULARITY", "GREEN",      "GREY",
    "HIDDEN",    "ID",           "INERTIA",     "INERTIAL",   "IN_PATCH",
    "LENGTH",    "LIMITS",       "LINE",        "MASS",       "MATRIX",
    "PARAMETER", "PI",           "PRINT",       "PRISM",      "PRISMATIC",
    "PURPLE",    "RADIUS",       "RANGE",       "RED",        "REFERENCE",
    "REST",      "REVOLUTE",     "ROD_X",       "ROD_Y",      "ROD_Z",
    "RX",        "RY",           "RZ",          "SEGMENTS",   "SELFCOLLISIONS",
    "SIN",       "SOLID",        "SPHERE",      "SPHERICAL",  "SPH_PRS_SPH",
    "SPH_SPH",   "SPRING",       "SQRT",        "STIFFNESS",  "TAN",
    "TORQUE",    "TR",           "TX",          "TXYZ",       "TY",
    "TZ",        "UNIVERSAL",    "VELOCITY",    "WHITE",      "XYSPRING",
    "YELLOW",    "INF",          "PWP"};

}  // namespace

bool IsWorldKeyword(std::string_view word) {
  const std::string upper = ToUpper(word);
  return std::find(std::begin(kKeywords), std::end(kKeywords), upper) != std::end(kKeywords);
}

}  // namespace cuik::world
