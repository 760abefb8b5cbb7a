#include "plant/integrator/cvode.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace roadrig::plant {

namespace {

std::string FlagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string out = name != nullptr ? name : "unknown";
  std::free(name);  // NOLINT(cppcoreguidelines-no-malloc)
  return out;
}

}  // namespace

struct CvodeIntegrator::Impl {
  const Model& model;
  const InputSource& inputs;
  CvodeOptions options;

  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  SUNNonlinearSolver nonlinear_solver = nullptr;
  void* mem = nullptr;

  std::int64_t n = 0;  // grid index of the state in `x`
  StateVector x = StateVector::Zero();
  double t_reached = 0.0;  // last time the solver was stopped (start of the current piece)
  double stop = 0.0;       // current stop time
  bool stop_is_breakpoint = false;
  double left_limit_from = std::numeric_limits<double>::infinity();
  std::string error;
  std::string solver_message;  // last message of the CVODE error handler
  Inputs in;
  Outputs out;
  StateVector xdot;
  SteerTrig trig;  // the memo of the last steering angle's sines (plant/core/model.h)

  Impl(const Model& m, const InputSource& src, const CvodeOptions& opt)
      : model(m), inputs(src), options(opt) {}

  ~Impl() {
    if (mem != nullptr) CVodeFree(&mem);
    if (nonlinear_solver != nullptr) SUNNonlinSolFree(nonlinear_solver);
    if (linear_solver != nullptr) SUNLinSolFree(linear_solver);
    if (matrix != nullptr) SUNMatDestroy(matrix);
    if (y != nullptr) N_VDestroy(y);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }

  bool Check(int flag, const char* call) {
    if (flag >= 0) return true;
    error = std::string("CVODE: ") + call + " failed with " + FlagName(flag);
    if (!solver_message.empty()) error += ": " + solver_message;
    return false;
  }

  static int Rhs(double t, N_Vector yv, N_Vector ydotv, void* user) {
    auto* self = static_cast<Impl*>(user);
    const Eigen::Map<const StateVector> state(N_VGetArrayPointer(yv));
    // At the end of a piece that stops at an input breakpoint, take the left limit.
    const double te =
        t >= self->left_limit_from
            ? std::nextafter(self->left_limit_from, -std::numeric_limits<double>::infinity())
            : t;
    self->inputs.Evaluate(te, &self->in);
    CalcTimeDerivatives(self->model, state, self->in, &self->xdot, &self->trig);
    if (!self->xdot.allFinite()) return 1;  // recoverable: CVODE retries with a smaller step
    Eigen::Map<StateVector>(N_VGetArrayPointer(ydotv)) = self->xdot;
    return 0;
  }

  static void ErrorHandler(int /*code*/, const char* /*module*/, const char* function, char* msg,
                           void* user) {
    auto* self = static_cast<Impl*>(user);
    self->solver_message = std::string(function) + ": " + msg;
  }

  bool Create() {
    if (!Check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create")) return false;
    y = N_VNew_Serial(kNumStates, ctx);
    if (y == nullptr) return Fail("N_VNew_Serial returned null");
    const bool adams = options.method == CvodeOptions::Method::kAdams;
    mem = CVodeCreate(adams ? CV_ADAMS : CV_BDF, ctx);
    if (mem == nullptr) return Fail("CVodeCreate returned null");
    if (!Check(CVodeSetErrHandlerFn(mem, &ErrorHandler, this), "CVodeSetErrHandlerFn"))
      return false;
    N_VConst(0.0, y);
    if (!Check(CVodeInit(mem, &Rhs, 0.0, y), "CVodeInit")) return false;
    if (!Check(CVodeSetUserData(mem, this), "CVodeSetUserData")) return false;
    if (!Check(CVodeSStolerances(mem, options.rtol, options.atol), "CVodeSStolerances")) {
      return false;
    }
    if (!Check(CVodeSetMaxNumSteps(mem, options.max_steps), "CVodeSetMaxNumSteps")) return false;
    if (options.max_step_s > 0.0 &&
        !Check(CVodeSetMaxStep(mem, options.max_step_s), "CVodeSetMaxStep")) {
      return false;
    }
    if (adams) {
      nonlinear_solver = SUNNonlinSol_FixedPoint(y, 0, ctx);
      if (nonlinear_solver == nullptr) return Fail("SUNNonlinSol_FixedPoint returned null");
      if (!Check(CVodeSetNonlinearSolver(mem, nonlinear_solver), "CVodeSetNonlinearSolver")) {
        return false;
      }
    } else {
      matrix = SUNDenseMatrix(kNumStates, kNumStates, ctx);
      if (matrix == nullptr) return Fail("SUNDenseMatrix returned null");
      linear_solver = SUNLinSol_Dense(y, matrix, ctx);
      if (linear_solver == nullptr) return Fail("SUNLinSol_Dense returned null");
      if (!Check(CVodeSetLinearSolver(mem, linear_solver, matrix), "CVodeSetLinearSolver")) {
        return false;
      }
    }
    return true;
  }

  bool Fail(const char* what) {
    error = std::string("CVODE: ") + what;
    return false;
  }

  // Arms the stop time for the piece that starts at t_reached: the next input breakpoint or the
  // target, whichever comes first.
  bool ArmStop(double t_target) {
    const double bp = inputs.NextBreakpoint(t_reached);
    stop_is_breakpoint = bp <= t_target;
    stop = stop_is_breakpoint ? bp : t_target;
    left_limit_from = stop_is_breakpoint ? stop : std::numeric_limits<double>::infinity();
    return Check(CVodeSetStopTime(mem, stop), "CVodeSetStopTime");
  }

  void ObserveAt(StepObserver* observer) {
    const double t = GridTime(n, options.grid_step_s);
    inputs.Evaluate(t, &in);
    CalcTimeDerivativesAndOutputs(model, x, in, &xdot, &out, observer->NeedsSlipAngles(n), &trig);
    observer->OnSample(StepSample{n, t, x, in, out});
  }

  bool AdvanceTo(std::int64_t index, StepObserver* observer) {
    const double t_target = GridTime(index, options.grid_step_s);
    t_reached = std::max(t_reached, GridTime(n, options.grid_step_s));
    if (index > n && !ArmStop(t_target)) return false;
    while (n < index) {
      if (observer != nullptr) ObserveAt(observer);
      const double tout = GridTime(n + 1, options.grid_step_s);
      for (;;) {
        double tret = 0.0;
        const int flag = CVode(mem, tout, y, &tret, CV_NORMAL);
        if (!Check(flag, "CVode")) {
          error += " (t = " + std::to_string(tret) + " s)";
          return false;
        }
        // At tout == tstop SUNDIALS before 6.6.1 may return CV_SUCCESS instead of
        // CV_TSTOP_RETURN: reaching the stop time is what counts.
        if (flag == CV_TSTOP_RETURN || tret >= stop) {
          t_reached = stop;
          if (stop_is_breakpoint) {
            // Restart at the breakpoint: the inputs are not smooth there (docs/model.md 10).
            if (!Check(CVodeReInit(mem, stop, y), "CVodeReInit")) return false;
          }
          if (stop < t_target && !ArmStop(t_target)) return false;
        }
        if (tret >= tout) break;
      }
      x = Eigen::Map<const StateVector>(N_VGetArrayPointer(y));
      ++n;
    }
    return true;
  }
};

CvodeIntegrator::CvodeIntegrator(const Model& model, const InputSource& inputs,
                                 const CvodeOptions& options)
    : impl_(std::make_unique<Impl>(model, inputs, options)) {
  // What was made before the failure is freed by ~Impl.
  if (!impl_->Create()) throw IntegratorError(impl_->error);
}

CvodeIntegrator::~CvodeIntegrator() = default;

double CvodeIntegrator::grid_step_s() const { return impl_->options.grid_step_s; }

StepStatus CvodeIntegrator::Reset(const StateVector& x0) {
  // A failure of an earlier run does not stick.
  impl_->error.clear();
  Impl& s = *impl_;
  s.n = 0;
  s.x = x0;
  s.t_reached = 0.0;
  s.solver_message.clear();
  Eigen::Map<StateVector>(N_VGetArrayPointer(s.y)) = x0;
  return s.Check(CVodeReInit(s.mem, 0.0, s.y), "CVodeReInit") ? StepStatus::kOk
                                                              : StepStatus::kIntegratorFailed;
}

StepStatus CvodeIntegrator::AdvanceTo(std::int64_t index, StepObserver* observer) {
  if (!impl_->error.empty()) return StepStatus::kIntegratorFailed;  // the run is over
  return impl_->AdvanceTo(index, observer) ? StepStatus::kOk : StepStatus::kIntegratorFailed;
}

void CvodeIntegrator::Observe(StepObserver* observer) {
  if (observer != nullptr) impl_->ObserveAt(observer);
}

std::int64_t CvodeIntegrator::index() const { return impl_->n; }
const StateVector& CvodeIntegrator::state() const { return impl_->x; }
const std::string& CvodeIntegrator::error() const { return impl_->error; }

long CvodeIntegrator::num_steps() const {  // NOLINT(google-runtime-int)
  long count = 0;                          // NOLINT(google-runtime-int)
  return CVodeGetNumSteps(impl_->mem, &count) == CV_SUCCESS ? count : -1;
}

long CvodeIntegrator::num_rhs_evals() const {  // NOLINT(google-runtime-int)
  long count = 0;                              // NOLINT(google-runtime-int)
  return CVodeGetNumRhsEvals(impl_->mem, &count) == CV_SUCCESS ? count : -1;
}

}  // namespace roadrig::plant
