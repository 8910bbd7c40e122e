#include "driver/brake_controller.hpp"

#include <string>

namespace labrador {

double brake_demand_from_text(const BrakeControllerParams& p, std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  const auto last = text.find_last_not_of(" \t");
  const std::string_view t =
      first == std::string_view::npos ? std::string_view{} : text.substr(first, last - first + 1);
  if (t == "release" || t == "off") return 0.0;
  if (t == "notch 1") return p.notch_1;
  if (t == "notch 2") return p.notch_2;
  if (t == "notch 3" || t == "full service") return p.notch_3;
  if (t == "emergency") return p.emergency;
  try {
    return parse_quantity(t, Dimension::acceleration);
  } catch (const UnitError& e) {
    throw UnitError("brake demand \"" + std::string(text) +
                    "\" is not understood; expected \"release\", \"notch 1\", \"notch 2\", \"notch 3\", "
                    "\"emergency\" or a deceleration such as \"9 %g\" (" +
                    e.what() + ")");
  }
}

}  // namespace labrador
