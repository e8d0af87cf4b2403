#include "peer_dispatch.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "../algorithms/common/error.h"
#include "../algorithms/common/registry.h"

namespace umvr {
namespace {

// Peers are dispatched by name and never join the registry (nor its tests).
TEST(PeerDispatch, PeersAreNotRegisteredAlgorithms) {
  EXPECT_TRUE(isPeerAlgorithm("vtk-bunyk"));
  EXPECT_TRUE(isPeerAlgorithm("vtk-zsweep"));
  EXPECT_FALSE(isPeerAlgorithm("bunyk"));
  EXPECT_EQ(findAlgorithm("vtk-bunyk"), nullptr);
  EXPECT_EQ(findAlgorithm("vtk-zsweep"), nullptr);
  for (const AlgorithmEntry& e : algorithms()) EXPECT_FALSE(isPeerAlgorithm(e.key)) << e.key;
}

// The peer gets the run's own arguments; xvfb-run wraps it only when there is no display.
TEST(PeerDispatch, ArgvCarriesTheRunArgumentsAndAddsXvfbWithoutDisplay) {
  RunArgs a;
  a.algorithm = "vtk-zsweep";
  a.scene.mesh = "builtin:cube-4-tet5";
  a.scene.size = "64x48";
  a.out = "result.json";
  const char* saved = std::getenv("DISPLAY");
  const std::string savedDisplay = saved ? saved : "";
  setenv("DISPLAY", ":42", 1);
  std::vector<std::string> argv = peerArgv(a);
  ASSERT_GE(argv.size(), 2u);
  EXPECT_TRUE(argv[0].ends_with("/umvr-vtk-peer")) << argv[0];
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  EXPECT_EQ(rest, toArgv(a));
  unsetenv("DISPLAY");
  argv = peerArgv(a);
  EXPECT_EQ(argv.size(), toArgv(a).size() + 7);
  EXPECT_EQ(argv[1], "-a");
  EXPECT_EQ(argv[2], "-n");
  EXPECT_GE(std::stoi(argv[3]), 100);
  EXPECT_TRUE(argv[6].ends_with("/umvr-vtk-peer")) << argv[6];
  if (saved) setenv("DISPLAY", savedDisplay.c_str(), 1);
}

// harness_test has no umvr-vtk-peer beside it: the reason names what to install.
TEST(PeerDispatch, MissingPeerIsAClearError) {
  EXPECT_NE(peerUnavailableReason("vtk-bunyk").find("not built"), std::string::npos);
  EXPECT_NE(peerUnavailableReason("nope").find("vtk-bunyk, vtk-zsweep"), std::string::npos);
  RunArgs a;
  a.algorithm = "vtk-bunyk";
  a.out = "x.json";
  try {
    execPeer(a);
    FAIL() << "execPeer returned";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--algorithm vtk-bunyk"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("libvtk9-dev"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace umvr
