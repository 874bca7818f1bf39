# A run's folder: its tables, events, pictures and summary.json, staged and switched in; and the single
# run, prepared, simulated and written in one call. Above pictures/, which it draws.
ridersim_library(outputs LINKS pictures SOURCES write_run.cpp single_run.cpp opensim_model.cpp)
