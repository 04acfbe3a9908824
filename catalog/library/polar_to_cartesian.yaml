name: polar_to_cartesian
kind: library
package: sbs://polar_to_cartesian.sbs
graph: polar_to_cartesian
label: Polar to Cartesian
category: transform
doc: "Wraps the image around the centre: x is read as the angle, y as the distance (stripes become rings)."
note: >-
  Ours from the docs (the inverse of Cartesian to Polar): output p shows the input at (atan2(p -
  c) / 2 pi, 2 |p - c|); the angle axis wraps, the radius axis clamps so the corners repeat the
  outermost ring. Orientation as Cartesian to Polar [uncertain].
inputs:
  - {name: input, type: color, primary: true, doc: "Image to convert; unconnected reads as transparent black"}
outputs:
  - {name: output, type: color, doc: "The image in Cartesian coordinates"}
versions:
  - id: shared_package
    package: sbs://cartesian_polar_transformation.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
