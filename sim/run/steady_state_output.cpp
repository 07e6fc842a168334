#include "sim/run/steady_state_output.hpp"

#include <string>
#include <utility>

namespace riser {
namespace {

using Numbers = std::vector<std::pair<std::string, double>>;

// The mean and its error bars; the mean only where the run is stationary. The integrated
// autocorrelation time is named `correlation_name`, in samples times `sample_unit`.
Numbers estimate_attributes(const MeanEstimate& e, bool stationary,
                            const std::string& correlation_name, double sample_unit) {
  Numbers numbers = {{"samples", static_cast<double>(e.samples)},
                     {"effective_samples", e.effective_samples},
                     {correlation_name, e.integrated_autocorrelation_time * sample_unit},
                     {"blocking_level", static_cast<double>(e.blocking_level)}};
  if (stationary) {
    numbers.insert(numbers.begin(), {{"mean", e.mean},
                                     {"standard_error", e.standard_error},
                                     {"standard_error_uncertainty", e.standard_error_uncertainty},
                                     {"naive_standard_error", e.naive_standard_error}});
  }
  return numbers;
}

}  // namespace

void add_steady_state(const SteadyState& state, const DiagnosticsRecorder::Residences& residences,
                      output::Results& results) {
  output::AttributeGroup steady{
      .path = "/steady",
      .text_attributes = {{"stationary", state.stationary ? "yes" : "no"},
                          {"reason", state.reason},
                          {"truncation_rule", "MSER-5 (White 1997)"},
                          {"standard_error_rule",
                           "block averaging (Flyvbjerg and Petersen "
                           "1989)"}},
      .number_attributes = {{"first_record", static_cast<double>(state.first_record)}}};
  if (state.stationary)
    steady.number_attributes.emplace_back("transient_end_s", state.transient_end_s);
  results.groups.push_back(std::move(steady));
  for (const SteadySeries& s : state.series) {
    output::AttributeGroup group{.path = "/steady/" + s.name,
                                 .text_attributes = {{"unit", s.unit}},
                                 .number_attributes = estimate_attributes(
                                     s.estimate, mean_reported(state, s), "autocorrelation_time_s",
                                     state.record_interval_s)};
    group.number_attributes.emplace_back("plateau", s.estimate.plateau ? 1.0 : 0.0);
    group.number_attributes.emplace_back("own_transient_found", s.truncation.found ? 1.0 : 0.0);
    if (s.truncation.found) {
      group.number_attributes.emplace_back(
          "own_transient_end_s",
          static_cast<double>(s.truncation.first_sample + 1) * state.record_interval_s);
    }
    results.groups.push_back(std::move(group));
  }
  output::AttributeGroup residence{
      .path = "/residence",
      .text_attributes = {{"unit", "s"}},
      // Its samples are departures, not records: the correlation is counted in departures.
      .number_attributes =
          estimate_attributes(state.residence, state.stationary && state.residence.plateau,
                              "autocorrelation_departures", 1.0)};
  if (state.stationary)
    residence.number_attributes.emplace_back("variance_s2", state.residence.variance);
  results.groups.push_back(std::move(residence));
  results.datasets.push_back({"/residence/exit_s",
                              "s",
                              "when each particle that entered through an opening left",
                              residences.exit_s,
                              {},
                              true});
  results.datasets.push_back({"/residence/residence_s",
                              "s",
                              "how long it had been in the riser",
                              residences.residence_s,
                              {},
                              true});
  results.datasets.push_back({"/residence/distribution", "1/s",
                              "E(t): the residence time distribution of the particles that "
                              "left after the transient, the response to a pulse of tracer",
                              state.residence_density_per_s});
  results.datasets.push_back(
      {"/residence/distribution_axis", "s", "bin centres", state.residence_bin_centres_s});
}

}  // namespace riser
