name: passthrough
kind: atomic
filter: passthrough
label: Dot (Passthrough)
category: helper
doc: Passes its input through unchanged (the graph's Dot helper).
inputs:
  - {name: input, type: variant, primary: true, doc: "Image passed through; unconnected gives transparent black"}
outputs:
  - {name: output, type: variant}
params: []
