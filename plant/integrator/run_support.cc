#include "plant/integrator/run_support.h"

#include "plant/integrator/cvode.h"
#include "plant/integrator/rk4.h"

namespace roadrig::plant::internal {

std::unique_ptr<Integrator> MakeIntegrator(const Model& model, const InputSource& inputs,
                                           const SimulationOptions& options) {
  if (options.integrator == IntegratorKind::kRk4) {
    return std::make_unique<Rk4Integrator>(model, inputs, options.step_s);
  }
  CvodeOptions cv = options.cvode;
  cv.grid_step_s = options.step_s;
  cv.method = options.integrator == IntegratorKind::kCvodeBdf ? CvodeOptions::Method::kBdf
                                                              : CvodeOptions::Method::kAdams;
  return std::make_unique<CvodeIntegrator>(model, inputs, cv);
}

}  // namespace roadrig::plant::internal
