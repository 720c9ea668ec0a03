// Which addresses the study server binds without --allow-remote (study/StudyServer.hpp isLoopbackAddress): numeric
// loopback addresses and "localhost" (bound as 127.0.0.1), never a host name or an address other machines reach.

#include "hscot/study/StudyServer.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace loopback_address_test {

TEST(LoopbackAddress, OnlyNumericLoopbackAndLocalhostNeedNoFlag) {
  for (const char* address : {"127.0.0.1", "127.1.2.3", "127.255.255.255", "::1", "0:0:0:0:0:0:0:1", "localhost"})
    EXPECT_TRUE(isLoopbackAddress(address)) << address;
  for (const char* address : {"0.0.0.0", "::", "192.0.2.1", "10.0.0.1", "128.0.0.1", "127.example.com",
                              "127.0.0.1.example.com", "localhost.example.com", "", "127", "::ffff:192.0.2.1"})
    EXPECT_FALSE(isLoopbackAddress(address)) << address;
  EXPECT_EQ(listenAddress("localhost"), "127.0.0.1");
  EXPECT_EQ(listenAddress("::1"), "::1");
}

}  // namespace loopback_address_test
}  // namespace hscot
