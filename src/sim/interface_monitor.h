#pragma once
// InterfaceMonitor: a Simbody PeriodicEventHandler that watches the driver's feet on the platform's
// load cells. The feet are welds (driver/driver_model.h), which can pull and hold any shear; a real
// shoe cannot. At every sample it classifies each foot (interface/load_cells.h) and logs the onset
// of each condition on its own (a foot on its toe that then slides logs both):
//   foot_lift_off  the foot would pull on the platform, or its COP leaves the sole (heel or toe up);
//   foot_slip      it presses, and its shear exceeds static friction times its normal force;
//   foot_contact_restored  it stands again (on its sole, within friction).
// From the first such event on, the run's loads at that foot are those of a foot held down, which
// the summary says. It changes nothing in the simulation.

#include <array>
#include <memory>

#include "control/event_log.h"
#include "core/simbody.h"
#include "interface/load_cells.h"
#include "model/attached_driver.h"

namespace ridersim::sim {

class InterfaceMonitor : public SimTK::PeriodicEventHandler {
 public:
  InterfaceMonitor(const SimTK::MultibodySystem& system, const model::AttachedDriver& driver, double period,
                   std::shared_ptr<control::EventLog> log);

  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  const SimTK::MultibodySystem& system_;
  const model::AttachedDriver& driver_;
  model::FootSupport support_;
  std::shared_ptr<control::EventLog> log_;
  mutable std::array<interface::FootContact, 2> last_{};  ///< per foot; both standing at the start
};

}  // namespace ridersim::sim
