# The bottom of the chain: every library links core, and with it the project's flags and the
# third-party libraries the whole pipeline uses.
ridersim_library(core SOURCES diagnostics.cpp input_file.cpp interrupt.cpp mobilizer_reactions.cpp paths.cpp read_log.cpp load_cache.cpp yaml_reader.cpp yaml_bounds.cpp)
target_compile_definitions(ridersim_core PUBLIC RIDERSIM_DATA_DIR="${RIDERSIM_DATA_DIR}")
target_link_libraries(ridersim_core
  PUBLIC ridersim_flags SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen yaml-cpp fmt::fmt
         nlohmann_json::nlohmann_json)
