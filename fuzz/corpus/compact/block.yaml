graph: "q\x01\"\u00e9"
nodes:
- id: n1
  type: input_color
  params:
    label: "==eq"
    outputsize: {absolute: [9, 9]}
