#include "core/diagnostics.h"

#include <algorithm>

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

namespace {
bool sameDiagnostic(const Diagnostic& a, const Diagnostic& b) {
  return a.severity == b.severity && a.file == b.file && a.line == b.line && a.column == b.column &&
         a.key == b.key && a.message == b.message;
}
}  // namespace

void Diagnostics::error(Diagnostic d) {
  d.severity = Diagnostic::Severity::Error;
  add(std::move(d));
}

void Diagnostics::warning(Diagnostic d) {
  d.severity = Diagnostic::Severity::Warning;
  add(std::move(d));
}

void Diagnostics::add(Diagnostic d) {
  const auto same = [&](const Diagnostic& other) { return sameDiagnostic(d, other); };
  if (std::none_of(items_.begin(), items_.end(), same)) items_.push_back(std::move(d));
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

bool Diagnostics::hasErrors() const {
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
  if (hasErrors()) throw InputError(items_);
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
