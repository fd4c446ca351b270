// The two textures of TP3, drawn in code so the repository's PNGs can be regenerated exactly
// (tools/make_textures.cpp writes them; REFERENCE.md, section Textures, gives the layouts).
#pragma once
#include "io/image.h"

namespace tp3 {

// 512x512 die atlas, 3x3 cells, as displayed top to bottom [ ][4][ ], [2][1][5], [ ][3][6].
// Faces: white with a thin grey (128) border line and round, anti-aliased black (0) pips laid
// out as on a real die and upright in the displayed image (2 and 3 on the top-left to
// bottom-right diagonal, 6 as two columns of three). Blank cells: opaque grey 128.
ImageRGBA8 makeDiceAtlas();

// 256x256 checkerboard of 8x8 squares of 32 px. The file's top-left texel (0,0) is in a black
// square; 8 squares being even, the bottom-left square (t = 0, s = 0) is then white. Square
// interiors are pure 0 or 255; each edge is softened over the two texels beside it (about 12
// and 243), the same across the wrap-around seam so the board tiles under REPEAT, and every
// texel of a black square stays a "black texel" (r, g, b < 0.1).
ImageRGBA8 makeCheckerboard();

}  // namespace tp3
