// The parameters of every Cuik tool, with the original's defaults (FORMATS.md §3). Read from
// `.param` files by param/param_reader.h.
#pragma once

#include <string>

namespace cuik {

/// World formulation used to generate equations.
enum class Representation { kLinks, kFlinks, kQlinks, kJoints };
/// Collision library named in the parameters (Cuik always uses FCL; the name is kept).
enum class CollisionEngine { kSolid, kVcollide, kPqp, kFcl, kCFcl, kBullet, kCBullet, kRigidcll, kNone };
/// How planners draw samples.
enum class Sampling { kAmbient, kKdtree, kTangent };

/// All parameters; the member initialisers are the documented defaults.
struct Params {
  double epsilon = 1e-6;             ///< EPSILON: numerical zero
  Representation representation = Representation::kFlinks;  ///< REPRESENTATION (see docs/design-notes.md)
  double rho = 0.45;                 ///< RHO: repeat pruning while a side shrinks below RHO
  double sigma = 0.1;                ///< SIGMA: a box this small is a solution
  double small_sigma = 1e-4;         ///< SMALL_SIGMA: pruning stops below this size
  int state_period = 1000;           ///< STATE_PERIOD: boxes between checkpoints
  int split_type = 1;                ///< SPLIT_TYPE / ERROR_SPLIT: 0 side, 1 error, 2 random
  int dummify = 1;                   ///< DUMMIFY: 0..4
  int safe_simplex = 6;              ///< SAFE_SIMPLEX: 0..7 (Cuik's LP bounds are always safe)
  int simplification_level = 2;      ///< SIMPLIFICATION_LEVEL: 0..3
  double lr2tm_q = 0.25;             ///< LR2TM_Q: Taylor relaxation below this side (quadratics)
  double lr2tm_s = 0.1;              ///< LR2TM_S: Taylor relaxation below this side (saddles)
  int n_solutions = 0;               ///< N_SOLUTIONS: stop after this many (0 = all)
  int max_newton_iterations = 0;     ///< MAX_NEWTON_ITERATIONS
  double r = 0.4;                    ///< R: chart radius
  double e = 0.4;                    ///< E: chart projection error
  double ce = 0.4;                   ///< CE: curvature tolerance
  double sr = 1.25;                  ///< SR: sampling radius
  double delta = 0.04;               ///< DELTA: path step
  double beta = 1.1;                 ///< BETA: GBF penalty factor
  int n_dof = 0;                     ///< N_DOF: manifold dimension (0 = from the sample)
  double gamma = 4;                  ///< GAMMA: RRT* radius constant
  int detect_bifurcations = 0;       ///< DETECT_BIFURCATIONS: 0, 1, 2
  int max_charts = 150000;           ///< MAX_CHARTS
  double max_planning_time = 600;    ///< MAX_PLANNING_TIME (s)
  int max_planning_iterations = 10001;  ///< MAX_PLANNING_ITERATIONS
  int max_nodes_rrt = 250000;        ///< MAX_NODES_RRT
  bool bi_rrt = true;                ///< BI_RRT
  bool rrt_graph = true;             ///< RRT_GRAPH
  double dynamic_domain = 0;         ///< DYNAMIC_DOMAIN
  CollisionEngine cd_engine = CollisionEngine::kSolid;  ///< CD_ENGINE
  Sampling sampling = Sampling::kTangent;  ///< SAMPLING
  double coef_temp = 1.1;            ///< COEF_TEMP: T-RRT temperature factor
  int nfail_max = 10;                ///< NFAIL_MAX
  int dynamics = 0;                  ///< DYNAMICS: 0..5
  double integration_time = 0;       ///< INTEGRATION_TIME
  double default_max_velocity = 100; ///< DEFAULT_MAX_VELOCITY
  int n_dynamic_actions = 0;         ///< N_DYNAMIC_ACTIONS
  double tau = 1;                    ///< TAU
  double lqr_planning_time = 0;      ///< LQR_PLANNING_TIME
  double dynamic_goal_error = 0.4;   ///< DYNAMIC_GOAL_ERROR (default 10*DELTA)
  bool g_compensation = false;       ///< G_COMPENSATION
  bool neg_lm = false;               ///< NEG_LM
  int g_axis = -3;                   ///< G_AXIS: +-1 X, +-2 Y, +-3 Z (0 none)
  double pretension = 1;             ///< PRETENSION
  double vdw_ratio = 0.8;            ///< VDW_RATIO
  double cut_x = 0;                  ///< CUT_X
  double cut_y = 0;                  ///< CUT_Y
  double cut_z = 0;                  ///< CUT_Z
};

}  // namespace cuik
