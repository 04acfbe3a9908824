name: pow_grayscale
kind: library
package: sbs://pow_grayscale.sbs
graph: pow_grayscale
label: "Pow Grayscale"
category: adjustment
doc: "Raises values to an exponent: darkens mid-tones above 1, brightens them below 1."
note: >-
  The graph is a Levels gamma (research code): x^e on [0, 1]-clamped values, exact for e in [1/9,
  9] and saturating outside that range (10 acts like 9) [uncertain: the saturation]; gray.
inputs:
  - {name: input, type: gray, primary: true, doc: "Image"}
outputs:
  - {name: output, type: gray, doc: "Result"}
params:
  - {name: exponent, type: float, default: 4, min: 0, max: 10, hard_min: 0,
     doc: "Exponent applied to every value"}
versions:
  - id: shared_package
    package: sbs://pow.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
