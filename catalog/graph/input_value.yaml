name: input_value
kind: input
label: Input Value
category: graph
doc: >-
  The input node of a connectable exposed parameter of the graph (a value input); it outputs the
  parameter's value, bound by the caller or else its default, for value connections ("#name"
  inputs) of other nodes.
note: >-
  The engine has image outputs only: the value is a 1x1 RGBA image holding its components, as a
  value processor returns it (a scalar s is (s, s, s, 1), float2 (x, y, 0, 1), float3 (x, y, z, 1);
  ints and bools as floats). The parameter's declared type (float, int, bool, vectors) decides
  how the value is converted; strings, gradients and curves are refused. The value type is the
  graph parameter's; the node itself carries only its identifier.
# a graph input (docs/constrained_decoding.md)
generate: no
inputs: []
outputs:
  - {name: output, type: color, value: true}
params:
  - {name: identifier, type: string, default: "", doc: "Identifier of the exposed graph parameter whose value the node outputs"}
