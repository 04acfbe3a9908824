name: cartesian_to_polar_grayscale
kind: library
package: sbs://cartesian_to_polar_grayscale.sbs
graph: cartesian_to_polar_grayscale
label: Cartesian to Polar (Grayscale)
category: transform
doc: "Unrolls the image around its centre: x becomes the angle, y the distance from the centre."
note: >-
  Ours from the docs ("X and Y to angle and radius"): output (u, v) shows the input at centre +
  v/2 (cos 2 pi u, sin 2 pi u); the orientation (angle origin at +x, radius growing downwards) is
  [uncertain]. Polar to Cartesian is the exact inverse mapping.
inputs:
  - {name: input, type: gray, primary: true, doc: "Image to convert; unconnected reads as transparent black"}
outputs:
  - {name: output, type: gray, doc: "The image in polar coordinates"}
versions:
  - id: shared_package
    package: sbs://cartesian_polar_transformation.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
