#include "core/diagnostics.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/utf8.h"

namespace ridersim {

std::string Diagnostic::format() const {
  std::string out;
  if (!file.empty()) {
    out += utf8::terminalSafe(file);
    if (line > 0) {
      out += ':' + std::to_string(line);
      if (column > 0) out += ':' + std::to_string(column);
    }
    out += ": ";
  }
  out += severity == Severity::Error ? "error: " : "warning: ";
  // A key or a value echoed here may hold control characters a terminal would obey.
  if (!key.empty()) out += utf8::terminalSafe(key) + ": ";
  out += utf8::terminalSafe(message, true);
  return out;
}

void Diagnostics::error(Diagnostic d) {
  d.severity = Diagnostic::Severity::Error;
  add(std::move(d));
}

void Diagnostics::warning(Diagnostic d) {
  d.severity = Diagnostic::Severity::Warning;
  add(std::move(d));
}

void Diagnostics::add(Diagnostic d) {
  if (!seen_.insert(d.format()).second) return;  // the same place, key and message: one cause
  const bool error = d.severity == Diagnostic::Severity::Error;
  const auto sameSeverity = [&](const Diagnostic& other) { return other.severity == d.severity; };
  if (static_cast<std::size_t>(std::count_if(items_.begin(), items_.end(), sameSeverity)) < kMaxListed) {
    items_.push_back(std::move(d));
  } else {
    ++(error ? omittedErrors_ : omittedWarnings_);
  }
}

void Diagnostics::append(const Diagnostics& other) {
  for (const Diagnostic& d : other.items_) add(d);
  omittedErrors_ += other.omittedErrors_;
  omittedWarnings_ += other.omittedWarnings_;
}

bool Diagnostics::hasErrors() const {
  if (omittedErrors_ > 0) return true;
  return std::any_of(items_.begin(), items_.end(), [](const Diagnostic& d) {
    return d.severity == Diagnostic::Severity::Error;
  });
}

std::vector<Diagnostic> Diagnostics::warnings() const {
  std::vector<Diagnostic> out;
  std::copy_if(items_.begin(), items_.end(), std::back_inserter(out), [](const Diagnostic& d) {
    return d.severity == Diagnostic::Severity::Warning;
  });
  return out;
}

void Diagnostics::throwIfErrors() const {
  if (!hasErrors()) return;
  std::vector<Diagnostic> listed = items_;
  if (omittedErrors_ + omittedWarnings_ > 0) {
    Diagnostic more;
    more.file = items_.back().file;
    more.message = fmt::format("and {} more error(s) and {} more warning(s) like those above (the first {} of each are listed)",
                               omittedErrors_, omittedWarnings_, kMaxListed);
    listed.push_back(std::move(more));
  }
  throw InputError(std::move(listed));
}

namespace {
std::string joinMessages(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) {
    if (!out.empty()) out += '\n';
    out += d.format();
  }
  return out;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinMessages(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InputError::InputError(std::string key, std::string message)
    : InputError(std::vector<Diagnostic>{
          Diagnostic{Diagnostic::Severity::Error, "", 0, 0, std::move(key), std::move(message)}}) {}

IoError::IoError(std::string path, std::string reason)
    : std::runtime_error("cannot write '" + path + "': " + reason), path_(std::move(path)), reason_(std::move(reason)) {}

}  // namespace ridersim
