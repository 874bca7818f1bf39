# Pictures of a finished run, drawn from its recorded configurations: snapshots, frames, the film, and a
# replay of a run folder (`ridersim render`). Above sim/ (the model and the traces they draw), below
# the writing of a run's folder.
ridersim_library(pictures LINKS sim SOURCES snapshots.cpp film.cpp replay.cpp ground_field.cpp browser_replay.cpp)
