#pragma once
// A small catalog for the CompactSBS tests, independent of the built-in one (which grows while
// other parts are written): every value kind, enums (dense and sparse), several outputs,
// variant ports and inheritable common parameters.
#include "catalog/catalog.h"

namespace mm::test {

inline const Catalog& compact_test_catalog() {
  static const Catalog cat = Catalog::from_yaml({
      {"common.yaml", R"(
common_params:
  - {name: outputsize, type: int2, default: [0, 0], inherit: relative_to_input, doc: "size"}
  - {name: format, type: enum, enum: [uint8, uint16, float16, float32], default: uint8,
     inherit: relative_to_parent, doc: "format"}
  - {name: tiling, type: enum, enum: [none, horizontal, vertical, both], default: both,
     inherit: relative_to_parent, doc: "tiling"}
  - {name: randomseed, type: int, default: 0, inherit: relative_to_parent, doc: "seed"}
)"},
      {"nodes.yaml", R"(
- name: blend
  kind: atomic
  filter: blend
  doc: Blends two images.
  mode: {param: colorswitch, default: color}
  inputs:
    - {name: source, type: variant, primary: true, doc: "fg"}
    - {name: destination, type: variant, doc: "bg"}
    - {name: opacity, type: gray, doc: "mask"}
  outputs:
    - {name: output, type: variant}
  params:
    - {name: colorswitch, type: bool, default: true, doc: "color mode"}
    - {name: blendingmode, type: enum, enum: [copy, add, subtract, multiply], default: copy,
       doc: "mode"}
    - {name: opacitymult, type: float, default: 1, min: 0, max: 1, doc: "opacity"}
- name: every
  kind: atomic
  filter: every
  doc: A node with a parameter of every value kind.
  inputs:
    - {name: input1, type: gray, doc: "in"}
  outputs:
    - {name: output, type: gray}
  params:
    - {name: b, type: bool, default: false, doc: "bool"}
    - {name: i, type: int, default: 3, doc: "int"}
    - {name: i2, type: int2, default: [1, 2], doc: "int2"}
    - {name: i3, type: int3, default: [0, 0, 0], doc: "int3"}
    - {name: i4, type: int4, default: [0, 0, 0, 0], doc: "int4"}
    - {name: f, type: float, default: 0.5, doc: "float"}
    - {name: f2, type: float2, default: [0, 0], doc: "float2"}
    - {name: f3, type: float3, default: [0, 0, 0], doc: "float3"}
    - {name: f4, type: float4, default: [0, 0, 0, 1], doc: "float4"}
    - {name: s, type: string, default: "", doc: "string"}
    - {name: g, type: gradient, doc: "gradient"}
    - {name: c, type: curve, doc: "curve"}
    - {name: e, type: enum, enum: [low, mid, high], enum_values: [1, 5, 9], default: mid,
       doc: "sparse enum"}
- name: split
  kind: atomic
  filter: split
  doc: Splits a color image into two grayscale images.
  inputs:
    - {name: input, type: color, primary: true, doc: "in"}
  outputs:
    - {name: r, type: gray}
    - {name: g, type: gray}
- name: uniform
  kind: atomic
  filter: uniform
  doc: A uniform color.
  inputs: []
  outputs:
    - {name: output, type: color}
  params:
    - {name: outputcolor, type: float4, default: [1, 1, 1, 1], doc: "color"}
- name: fxmaps
  kind: atomic
  filter: fxmaps
  doc: An FX-map.
  inputs:
    - {name: background, type: variant, doc: "bg"}
  outputs:
    - {name: output, type: variant}
  params:
    - {name: colorswitch, type: enum, enum: [gray, color], default: color, doc: "mode"}
- name: output
  kind: output
  common: false
  doc: A graph output.
  inputs:
    - {name: inputNodeOutput, type: variant, primary: true, required: true, doc: "image"}
  outputs:
    - {name: output, type: variant}
  params:
    - {name: identifier, type: string, default: "", doc: "id"}
    - {name: usage, type: string, default: "", doc: "usage"}
    - {name: label, type: string, default: "", doc: "label"}
    - {name: group, type: string, default: "", doc: "group"}
)"},
  });
  return cat;
}

}  // namespace mm::test
