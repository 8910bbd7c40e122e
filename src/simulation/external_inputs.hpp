// simulation/external_inputs.hpp — inputs from outside the model that replace
// what its own controllers would give, for a controller written elsewhere
// (labrador.Simulation in Python, docs/python.md "Step by step").
//
// Each field is an optional override, honoured by step() at the stage that
// would otherwise compute it; an empty optional — or an empty vector — leaves
// the built-in behaviour, so run() with no overrides is the model of the paper:
//   brake_demand            §3.5: replaces the driver's demand at (t, x)
//                           (environment stage), before allocation to the
//                           vehicles (§2.2) and blending (§3.8)
//   friction_force_demand   §2.2/§3.8: per wheelset, the friction brake force
//                           asked at the rail after blending; it then passes
//                           the dead time and pneumatic lags (§2.7)
//   wsp_release             §2.7: per wheelset, release (true) or apply
//                           (false) the friction brake at the cylinder, in
//                           place of its WSP channel's release state
//   sanding_request         §2.8: per fitted sander (in Model::sanders order),
//                           in place of the WSP & FB module's request
// The built-in WSP still monitors slide (so events, dynamic brake isolation and
// the compensating allocation follow its own releases, not the overrides); a
// controller that replaces it runs with train.*.wsp.enabled = false.
#pragma once

#include <optional>
#include <vector>

#include "simulation/model.hpp"

namespace labrador {

struct ExternalInputs {
  std::optional<double> brake_demand;                        // [m/s²]
  std::vector<std::optional<double>> friction_force_demand;  // per wheelset, at the rail [N]
  std::vector<std::optional<bool>> wsp_release;              // per wheelset
  std::vector<std::optional<bool>> sanding_request;          // per sander
};

// No overrides, with a slot per wheelset and per sander to set.
[[nodiscard]] inline ExternalInputs make_external_inputs(const Model& m) {
  ExternalInputs in;
  in.friction_force_demand.resize(m.wheelsets.size());
  in.wsp_release.resize(m.wheelsets.size());
  in.sanding_request.resize(m.sanders.size());
  return in;
}

// The override for item i, if any (an empty vector overrides nothing).
template <class T>
[[nodiscard]] std::optional<T> external_input(const std::vector<std::optional<T>>& v, std::size_t i) noexcept {
  return i < v.size() ? v[i] : std::nullopt;
}

}  // namespace labrador
