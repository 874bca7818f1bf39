#pragma once
// What happened during a run, in time order: safety triggers, mode changes, faults. Event handlers
// append to it (they are const in Simbody, so they hold it by pointer); the outputs stage writes it.

#include <string>
#include <vector>

#include "core/run_event_kind.h"

namespace ridersim::control {

struct RunEvent {
  double time = 0;     ///< [s]
  RunEventKind kind = RunEventKind::Stopped;  ///< events.csv writes its name (run_event_kind.h)
  double value = 0;    ///< the triggering value, in the unit the name or detail gives
  std::string detail;  ///< a sentence for people
};

class EventLog {
 public:
  void add(RunEvent e) { events_.push_back(std::move(e)); }
  void add(double time, RunEventKind kind, double value, std::string detail) {
    add({time, kind, value, std::move(detail)});
  }
  const std::vector<RunEvent>& events() const { return events_; }
  /// The first event of `kind`, or nullptr.
  const RunEvent* first(RunEventKind kind) const {
    for (const RunEvent& e : events_)
      if (e.kind == kind) return &e;
    return nullptr;
  }
  /// How many events of `kind` there were.
  int count(RunEventKind kind) const {
    int n = 0;
    for (const RunEvent& e : events_) n += e.kind == kind;
    return n;
  }

 private:
  std::vector<RunEvent> events_;
};

}  // namespace ridersim::control
