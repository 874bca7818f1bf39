#pragma once
// Reads and validates a study file (scenarios/studies/*.yaml; src/study/README.md, "Studies" lists its keys).

#include <string>

#include "study/study_spec.h"

namespace ridersim::study {

/// Loads `file` (every error of the file at once, as InputError). The base scenario is not read here:
/// the plan (study/study_plan.h) checks every run's scenario before any run starts.
StudySpec loadStudy(const std::string& file);
StudySpec parseStudy(const std::string& text, const std::string& name);

}  // namespace ridersim::study
