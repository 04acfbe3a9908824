name: premult_to_straight
kind: library
package: sbs://premult_to_straight.sbs
graph: premult_to_straight
label: "Pre-Multiplied to Straight"
category: adjustment
doc: "Divides the RGB by the alpha (premultiplied to straight alpha)."
note: >-
  Exact: rgb / a clamped to [0, 1], 0 where a is 0; alpha unchanged.
inputs:
  - {name: input, type: color, primary: true, doc: "Premultiplied color image"}
outputs:
  - {name: output, type: color, doc: "Straight-alpha image"}
versions:
  - id: shared_package
    package: sbs://pre_multiply_straight.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
