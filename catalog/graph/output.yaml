name: output
kind: output
label: Output
category: graph
doc: A graph output; its usage (baseColor, normal, roughness, metallic, height, ...) names the map.
common: false
inputs:
  - {name: inputNodeOutput, type: variant, primary: true, required: true, doc: "The image to output"}
outputs:
  - {name: output, type: variant}
params:
  - {name: identifier, type: string, default: "", doc: "Identifier of the graph output"}
  - {name: usage, type: string, default: "", doc: "Usage: baseColor, normal, roughness, metallic, height, or any other"}
  - {name: label, type: string, default: "", doc: "Label shown in the UI"}
  - {name: group, type: string, default: "", doc: "Output group (Designer uses Material)"}
