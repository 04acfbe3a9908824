name: splatter_color
kind: library
package: sbs://splatter_color.sbs
graph: splatter_color
label: Splatter Color
category: pattern
doc: Scatters copies of a colour Source (with its alpha) on a 2^Grid_Number grid with random offset, rotation, size and colour.
note: >-
  The evaluation is ours, the layout of splatter (one stamp per cell of a 2^Grid_Number grid,
  sizes in percent of a cell, Disorder / 1000 of the image displacement, rotations in degrees,
  Size_Var, Gain, Pan). Each stamp's coverage is Source_alpha (or the Source alpha; unconnected
  Source: a white disc) times Gain; where stamps overlap the most opaque one wins and is
  composited over Background_Color; Color_Var multiplies each channel of a stamp by 1 - Color_Var
  x a random draw. Output_Min..Max levels the RGB. Max-coverage compositing and the per-channel
  colour variation are [uncertain].
  bilinear_mipmap samples mip pyramids of the Source and Source_alpha (2x2 box means, wrapping)
  trilinearly, at the level of the texels one output pixel spans in that stamp (from its
  size and rotation; level 0, plain bilinear, when a texel covers a pixel or more), as Tile
  Sampler does.
inputs:
  - {name: Source, type: color, doc: "The colour pattern to scatter (unconnected: a white disc)"}
  - {name: Source_alpha, type: gray, doc: "Optional coverage of the pattern (default: Source alpha)"}
outputs:
  - {name: Splatter, type: color, doc: "The scattered patterns"}
params:
  - {name: Pattern_size_width, type: float, default: 100, min: 0, max: 1000,
     doc: "Width of every stamp in percent of its grid cell"}
  - {name: Pattern_size_height, type: float, default: 100, min: 0, max: 1000,
     doc: "Height of every stamp in percent of its grid cell"}
  - {name: Rotation, type: float, default: 0, min: 0, max: 360,
     doc: "Rotation of every stamp in degrees"}
  - {name: Rotation_Var, type: float, default: 0, min: 0, max: 360,
     doc: "Random extra rotation of each stamp, up to this many degrees"}
  - {name: Gain, type: float, default: 1, min: 0, max: 1,
     doc: "Opacity of every stamp"}
  - {name: Pan_X, type: float, default: 0, min: -100, max: 100,
     doc: "Moves the whole layout horizontally, in percent of the image"}
  - {name: Pan_Y, type: float, default: 0, min: -100, max: 100,
     doc: "Moves the whole layout vertically, in percent of the image"}
  - {name: Disorder, type: float, default: 0, min: 0, max: 100,
     doc: "Random displacement of each stamp, up to Disorder / 1000 of the image"}
  - {name: Grid_Number, type: int, default: 4, min: 0, max: 8, hard_min: 0, hard_max: 8,
     doc: "Grid subdivision: 2^Grid_Number stamps along each side"}
  - {name: Disorder_Angle, type: float, default: 0, min: 0, max: 360,
     doc: "Direction of the displacement in degrees (when not random)"}
  - {name: Disorder_Random, type: bool, default: false,
     doc: "Displaces each stamp in a random direction instead of Disorder_Angle"}
  - {name: Size_Var, type: float, default: 0, min: 0, max: 1,
     doc: "Random shrinking of each stamp (fraction)"}
  - {name: image_input_filtering, type: enum, enum: [bilinear_mipmap, bilinear, nearest],
     default: bilinear_mipmap, doc: "Sampling of the Source: trilinear in a mip pyramid (no aliasing of small stamps), bilinear or nearest"}
  - {name: Output_Min, type: float, default: 0, min: 0, max: 1,
     doc: "Output level of black (RGB)"}
  - {name: Output_Max, type: float, default: 1, min: 0, max: 1,
     doc: "Output level of white (RGB)"}
  - {name: Background_Color, type: float4, default: [0, 0, 0, 1], min: 0, max: 1,
     doc: "Colour under the stamps"}
  - {name: Color_Var, type: float, default: 0, min: 0, max: 1,
     doc: "Random variation of each stamp's colour (per channel darkening)"}
