#pragma once
// What happened during a run, in time order: safety triggers, mode changes, faults. Event handlers
// append to it (they are const in Simbody, so they hold it by pointer); the outputs stage writes it.

#include <string>
#include <vector>

#include "core/run_event_kind.h"

namespace ridersim {

struct RunEvent {
  double time = 0;     ///< [s]
  std::string name;    ///< nameOf(RunEventKind), e.g. "safety_trigger_platform_force"
  double value = 0;    ///< the triggering value, in the unit the name or detail gives
  std::string detail;  ///< a sentence for people
};

class EventLog {
 public:
  void add(RunEvent e) { events_.push_back(std::move(e)); }
  void add(double time, RunEventKind kind, double value, std::string detail) {
    add({time, std::string(nameOf(kind)), value, std::move(detail)});
  }
  const std::vector<RunEvent>& events() const { return events_; }
  /// The first event called `name`, or nullptr.
  const RunEvent* first(const std::string& name) const {
    for (const RunEvent& e : events_)
      if (e.name == name) return &e;
    return nullptr;
  }
  const RunEvent* first(RunEventKind kind) const { return first(std::string(nameOf(kind))); }

 private:
  std::vector<RunEvent> events_;
};

}  // namespace ridersim
