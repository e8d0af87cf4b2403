// ParaView's transfer-function preset JSON (Color Map Editor -> "Save to preset" -> Export,
// or an exported .json from the preset dialog) as a TransferFunction (ARCHITECTURE.md §2):
//
//   [{"Name": "...", "ColorSpace": "RGB",
//     "RGBPoints": [x0, r0, g0, b0,  x1, r1, g1, b1, ...],
//     "Points":    [x0, a0, 0.5, 0.0,  x1, a1, 0.5, 0.0, ...]}]
//
// The first preset of the array (or a single object) is used. RGBPoints is required; Points
// (scalar opacity: x, opacity, midpoint, sharpness) is required too, since a volume needs an
// opacity. The control points are the union of both lists' x; colour is interpolated
// linearly in RGB (ParaView's other colour spaces, e.g. "Diverging", bend the colour
// between points: use more points, or "RGB"). ParaView's opacity a over its scalar opacity
// unit distance d becomes the extinction tau = -ln(1 - a) / d, so that a slab of depth d
// with that tau lets 1 - a through, as in VTK's volume mappers; a >= 1 is taken as
// 1 - 1e-6. Only linear opacity pieces (midpoint 0.5, sharpness 0, ParaView's default) are
// accepted. Other keys (NanColor, Creator, ...) are ignored.
#pragma once
#include <string>

#include "transfer_function.h"

namespace umvr {

// Throws InputError naming the file and the key at fault.
TransferFunction loadParaViewPreset(const std::string& path, double unitDistance);
TransferFunction parseParaViewPreset(const std::string& text, const std::string& source, double unitDistance);

}  // namespace umvr
