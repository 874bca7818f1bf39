#pragma once
// The one way ridersim includes Simbody.
//
// Debian's Simbody 3.7 is compiled without NDEBUG, and the layout of some of its classes depends on
// that macro (SimTK::CacheEntryInfo in StateImpl.h). Code compiled against it with NDEBUG defined
// crashes inside realizeTopology(), so refuse to build that way instead.
#ifdef NDEBUG
#error "ridersim must not be compiled with NDEBUG: Debian's Simbody is built without it (see CMakeLists.txt)"
#endif

#include <Simbody.h>

// Never put `using namespace SimTK;` at namespace scope in a file that also uses Eigen: SimTK's
// catch-all comparison operators break Eigen's templates. Qualify with SimTK:: instead.
