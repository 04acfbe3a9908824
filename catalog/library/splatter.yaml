name: splatter
kind: library
package: sbs://splatter.sbs
graph: splatter
label: Splatter
category: pattern
doc: Scatters copies of the Source image on a 2^Grid_Number grid with random offset, rotation, size and brightness.
note: >-
  The evaluation is ours from the documented parameters and the known construction: one stamp
  per cell of a 2^Grid_Number x 2^Grid_Number grid, Pattern_size_width/height percent of the cell,
  moved by up to Disorder / 1000 of the image (towards Disorder_Angle degrees, or a random
  direction with Disorder_Random), turned by Rotation + a random part up to Rotation_Var degrees,
  shrunk by up to Size_Var and dimmed by up to Lum_Var at random, times Gain, shifted by Pan_X/Y
  percent of the image; stamps combine by max over Background_color, then Output_Min..Max levels
  the result. Stamps wrap around the border, so it tiles. With Source unconnected a bell spot is
  stamped (ours). Max blending replaces Designer's max/copy mix and the random offset length is a
  uniform draw [uncertain].
  bilinear_mipmap samples a mip pyramid of the Source (2x2 box means, wrapping) trilinearly, at
  the level of the texels one output pixel spans in that stamp (from its size and rotation; level
  0, plain bilinear, when a texel covers a pixel or more), as Tile Sampler does.
inputs:
  - {name: Source, type: gray, doc: "The pattern to scatter (unconnected: a bell spot)"}
outputs:
  - {name: Splatter_Grayscale, type: gray, doc: "The scattered patterns"}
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
     doc: "Brightness of every stamp"}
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
     doc: "Output level of black"}
  - {name: Output_Max, type: float, default: 1, min: 0, max: 1,
     doc: "Output level of white"}
  - {name: Background_color, type: float, default: 0, min: 0, max: 1,
     doc: "Luminance under the stamps"}
  - {name: Lum_Var, type: float, default: 0, min: 0, max: 1,
     doc: "Random dimming of each stamp (fraction)"}
