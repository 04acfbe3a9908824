name: shuffle
kind: atomic
filter: shuffle
label: Channel Shuffle
category: channels
doc: Builds a color image whose channels are picked from the channels of two inputs.
note: >-
  A grayscale input gives its value for R, G, B and A. An unconnected input reads as 0 in every
  channel. Both inputs are variant ports of the same kind: a gray and a color input together
  are a type mismatch here, while Designer accepts the mix.
inputs:
  - {name: input1, type: variant, primary: true, doc: "First source (channels 0-3)"}
  - {name: input2, type: variant, doc: "Second source (channels 4-7)"}
outputs:
  - {name: output, type: color}
params:
  - {name: channelred, type: enum, default: input1_red,
     enum: [input1_red, input1_green, input1_blue, input1_alpha, input2_red, input2_green, input2_blue, input2_alpha],
     doc: "Source channel of the output red"}
  - {name: channelgreen, type: enum, default: input1_green,
     enum: [input1_red, input1_green, input1_blue, input1_alpha, input2_red, input2_green, input2_blue, input2_alpha],
     doc: "Source channel of the output green"}
  - {name: channelblue, type: enum, default: input1_blue,
     enum: [input1_red, input1_green, input1_blue, input1_alpha, input2_red, input2_green, input2_blue, input2_alpha],
     doc: "Source channel of the output blue"}
  - {name: channelalpha, type: enum, default: input1_alpha,
     enum: [input1_red, input1_green, input1_blue, input1_alpha, input2_red, input2_green, input2_blue, input2_alpha],
     doc: "Source channel of the output alpha"}
