// UnusedLoopbackAddress: an address a client test can dial to meet no
// server, for retries, deadlines and "cannot reach server" errors.
#pragma once

#include <string>

namespace clawplan::test_support {

// "127.0.0.1:PORT" of a loopback port nothing listens on (bound, then
// released).
std::string UnusedLoopbackAddress();

}  // namespace clawplan::test_support
