ridersim_library(interface LINKS core SOURCES grip_coupling.cpp interface_loader.cpp load_cells.cpp)
