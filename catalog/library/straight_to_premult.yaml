name: straight_to_premult
kind: library
package: sbs://straight_to_premult.sbs
graph: straight_to_premult
label: "Straight to Pre-Multiplied"
category: adjustment
doc: "Multiplies the RGB by the alpha (straight to premultiplied alpha)."
note: >-
  Exact: rgb x a, alpha unchanged.
inputs:
  - {name: input, type: color, primary: true, doc: "Straight-alpha color image"}
outputs:
  - {name: output, type: color, doc: "Premultiplied image"}
versions:
  - id: shared_package
    package: sbs://pre_multiply_straight.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
