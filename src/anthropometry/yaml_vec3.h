#pragma once
// Moved to core/yaml_vec3.h (a YAML helper, not anthropometry). This forwarder only keeps
// sim/scenario_loader.cpp compiling until its rewrite includes core/yaml_vec3.h; then delete it.

#include "core/yaml_vec3.h"
