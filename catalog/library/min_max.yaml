name: min_max
kind: library
package: sbs://min_max.sbs
graph: min_max
label: Min Max
category: adjustment
doc: The darkest and the brightest value of a grayscale image, each as a flat image (for remapping, levels and masks).
note: >-
  Exact: the global minimum and maximum over every pixel (reduced per row, independent of the
  thread count), written as uniform images of the node's size. An unconnected input gives 0 and
  0. Substance computes them on the GPU by successive reductions; that the outputs are full-size
  uniform images is [uncertain].
inputs:
  - {name: Input, type: gray, primary: true, doc: "Grayscale image"}
outputs:
  - {name: min, type: gray, doc: "Smallest value, everywhere"}
  - {name: max, type: gray, doc: "Largest value, everywhere"}
