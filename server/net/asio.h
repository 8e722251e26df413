#pragma once
// The one way server code includes Boost.Asio (1.74; docs: DEBIAN-NOTES).
// <utility> first: Asio's awaitable header uses std::exchange without it.
// clang's coroutine detection and separate compilation are set by CMake
// (BOOST_ASIO_HAS_CO_AWAIT, BOOST_ASIO_HAS_STD_COROUTINE,
// BOOST_ASIO_SEPARATE_COMPILATION; asio_impl.cpp compiles Asio once).

#include <utility>

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/redirect_error.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <boost/asio/write.hpp>

namespace paprsek::net {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Strand = asio::strand<asio::io_context::executor_type>;

}  // namespace paprsek::net
