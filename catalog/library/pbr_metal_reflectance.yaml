name: pbr_metal_reflectance
kind: library
package: sbs://pbr_metal_reflectance.sbs
graph: pbr_metal_reflectance
label: "PBR Metal Reflectance"
category: material
doc: "A uniform base color (or specular color) of a pure metal picked from a list."
note: >-
  Uniform colour: the widely published linear F0 reflectances of the metals (gold 1.0/0.766/0.336,
  silver 0.972/0.960/0.915, ...) encoded to sRGB, alpha 1. The metal list and its order are the
  documented ones; the parameter identifier metal_color and the default gold are [uncertain] (the
  corpus instance sets no parameter).
outputs:
  - {name: output, type: color, doc: "The metal colour (sRGB)"}
params:
  - {name: metal_color, type: enum, default: gold, enum: [gold, silver, aluminium, iron, copper, titanium, nickel, cobalt, platinum],
     doc: "The metal"}
versions:
  - id: designer_ids
    package: sbs://pbr_metal_reflectance.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids); AdobeDocs/substance-3d-designer.en help/compositing-graphs/nodes-reference-for-com/node-librar
      y/material-filters/pbr-utilities/pbr-metal-reflectance/pbr-metal-reflectance.md (metal order)
    params:
      metal_colors: metal_color
