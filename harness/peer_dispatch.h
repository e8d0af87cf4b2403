// Peer renderers (issue 14): other people's implementations measured beside ours, which are
// not in the algorithm registry (they are not robust and not ours to fix). Each lives in its
// own executable that speaks the `umvr run` contract, so that their libraries (VTK) never
// load with umvr; `umvr run --algorithm vtk-bunyk ...` hands the same arguments over to it.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "run_args.h"

namespace umvr {

// "vtk-bunyk, vtk-zsweep" (whether built or not).
bool isPeerAlgorithm(std::string_view name);
std::string peerList();
// Why `name`'s peer cannot run here ("" when it can): its executable not built beside umvr,
// or no X display and no xvfb-run on PATH.
std::string peerUnavailableReason(std::string_view name);
// The argv that runs the peer: its executable beside umvr, inside `xvfb-run -a` when
// DISPLAY is unset (VTK's mappers need a GL context even off screen).
std::vector<std::string> peerArgv(const RunArgs& args);
// Replace this process with the peer (exit status and peak RSS are then the peer's, as the
// matrix measures them). Throws InputError when it cannot run.
[[noreturn]] void execPeer(const RunArgs& args);

}  // namespace umvr
