name: input_color
kind: input
label: Input Color
category: graph
doc: A color image input of the graph; when left unbound it outputs its default color.
# a graph input (docs/constrained_decoding.md)
generate: no
inputs: []
outputs:
  - {name: output, type: color}
params:
  - {name: identifier, type: string, default: "", doc: "Identifier of the graph input"}
  - {name: label, type: string, default: "", doc: "Label shown in the UI"}
  - {name: default, type: float4, default: [0, 0, 0, 1], doc: "Color used when no image is bound"}
