name: valueprocessor
kind: atomic
filter: valueprocessor
label: Value Processor
category: function
doc: Computes one value with a function graph, once; it may sample its image inputs at constant positions.
note: >-
  The engine has image outputs only: the value is returned as a 1x1 RGBA image holding its
  components (x, y, z, w; a scalar s is (s, s, s, 1), float2 (x, y, 0, 1), float3 (x, y, z, 1); ints
  and bools as floats), so gray consumers read the scalar back through the RGB mean. The value type
  is the function's result type. The output is a value output: no format clamps it (values
  outside [0, 1] reach their readers at 8/16-bit formats too) and it does not decide the
  gray/colour mode of a variant node it feeds. Eight image inputs (input, input:1 ... input:7), each gray or
  color on its own (port type any).
# in the grammar; not proposed by the embedded model: its value output needs value connections (docs/constrained_decoding.md)
generate: allowed
inputs:
  - {name: input, type: any, primary: true, doc: "Image read by samplers with input index 0"}
  - {name: "input:1", type: any, doc: "Image read by samplers with input index 1"}
  - {name: "input:2", type: any, doc: "Image read by samplers with input index 2"}
  - {name: "input:3", type: any, doc: "Image read by samplers with input index 3"}
  - {name: "input:4", type: any, doc: "Image read by samplers with input index 4"}
  - {name: "input:5", type: any, doc: "Image read by samplers with input index 5"}
  - {name: "input:6", type: any, doc: "Image read by samplers with input index 6"}
  - {name: "input:7", type: any, doc: "Image read by samplers with input index 7"}
outputs:
  - {name: output, type: color, value: true}
params:
  - {name: function, type: string, default: "",
     doc: "Function graph computing the value (a dynamic value); empty gives float 0"}
