// Compiles Boost.Asio once for the whole program (separate compilation).
#include <utility>

#include <boost/asio/impl/src.hpp>
