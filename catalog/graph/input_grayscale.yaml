name: input_grayscale
kind: input
label: Input Grayscale
category: graph
doc: A grayscale image input of the graph; when left unbound it outputs its default value.
# a graph input (docs/constrained_decoding.md)
generate: no
inputs: []
outputs:
  - {name: output, type: gray}
params:
  - {name: identifier, type: string, default: "", doc: "Identifier of the graph input"}
  - {name: label, type: string, default: "", doc: "Label shown in the UI"}
  - {name: default, type: float, default: 0, doc: "Value used when no image is bound"}
