# The scenario stage: a scenario file read, validated and converted to SI (the schema and its loader).
# It names model kinds (integrator, driver kind, disturbances) and checks camera views (render).
ridersim_library(scenario LINKS model render SOURCES scenario_loader.cpp setting_views.cpp)
