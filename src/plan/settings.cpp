#include "riskpath/plan/settings.hpp"

#include "riskpath/error.hpp"

namespace riskpath {

void switch_algorithm(OptimizerSettings& settings, Algorithm algorithm) {
  if (algorithm == settings.algorithm) return;
  const IgaParams defaults;
  settings.iga.population = defaults.population;
  settings.iga.generations = defaults.generations;
  settings.fast = FastParams{};
  settings.algorithm = algorithm;
}

const char* to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::fast: return "fast";
    case Algorithm::iga: return "iga";
  }
  return "?";
}

void validate(const OptimizerSettings& settings) {
  validate(settings.iga);
  const FastParams& f = settings.fast;
  require_in_range("optimizer.samples", f.samples, 8, 100000);
  require_in_range("optimizer.starts", f.starts, 1, 64);
  require_greater("optimizer.local_step_share", f.local_step_share, 0.0);
  require_in_range("optimizer.local_step_share", f.local_step_share, 0.0, 1.0);
  require_greater("optimizer.polish_step_share", f.polish_step_share, 0.0);
  require_in_range("optimizer.polish_step_share", f.polish_step_share, 0.0, 1.0);
  require_in_range("optimizer.escalation_evaluations", f.escalation_evaluations, 0, 1e7);
  validate(f.local);
  require_in_range("optimizer.threads", settings.threads, 0, 256);
  validate(IgaParams{.time_budget_ms = settings.time_budget_ms});
}

}  // namespace riskpath
