name: scratches_2
kind: library
package: sbs://scratches_2.sbs
graph: scratches_2
label: Scratches 2
category: noise
doc: Thin curved scratches (arcs) in random directions and brightness on black, a splatter of bent strokes.
note: >-
  The evaluation is ours (the library graph is not documented or public): the splatter layout of
  Scratches 1 (one scratch per cell of a 2^Grid_Number grid, displaced by up to Disorder / 1000
  of the image in a random direction, turned by Rotation + up to Rotation_Var degrees from
  vertical, shrunk by up to Size_Var, dimmed by up to Lum_Var) with curved strokes: a circular
  arc Pattern_size_height percent of its cell long and a tenth of Pattern_size_width percent
  wide, bent by up to one radian either way, fading parabolically towards both ends, in
  eight antialiased segments, combined by max; it tiles and is seeded. The package, the output
  name, the parameter identifiers (borrowed from Scratches 1), the defaults and the arc shape
  are [uncertain].
outputs:
  - {name: Scratches, type: gray, doc: "The scratches"}
params:
  - {name: Pattern_size_width, type: float, default: 100, min: 0, max: 1000,
     doc: "Stamp width in percent of its grid cell (the scratch is a tenth of it)"}
  - {name: Pattern_size_height, type: float, default: 600, min: 0, max: 1000,
     doc: "Scratch length in percent of its grid cell"}
  - {name: Rotation, type: float, default: 0, min: 0, max: 360,
     doc: "Rotation of every scratch in degrees (0: vertical)"}
  - {name: Rotation_Var, type: float, default: 180, min: 0, max: 360,
     doc: "Random extra rotation of each scratch, up to this many degrees"}
  - {name: Disorder, type: float, default: 20, min: 0, max: 100,
     doc: "Random displacement of each scratch, up to Disorder / 1000 of the image"}
  - {name: Grid_Number, type: int, default: 3, min: 0, max: 6, hard_min: 0, hard_max: 8,
     doc: "Grid subdivision: 2^Grid_Number scratches along each side"}
  - {name: Size_Var, type: float, default: 0.4, min: 0, max: 1,
     doc: "Random shortening of each scratch (fraction)"}
  - {name: Lum_Var, type: float, default: 0.5, min: 0, max: 1,
     doc: "Random dimming of each scratch (fraction)"}
