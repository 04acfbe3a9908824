graph: TestTextures
nodes:
- {id: uniform_1, type: uniform, params: {outputcolor: [0.7791667, 0.8333333, 0, 1]}}
- {id: output_1, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: uniform_1}, params: {label: "Base Color", group: Material}}
- {id: normal_1, type: normal, params: {input2alpha: false}}
- {id: output_2, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_1}, params: {label: Normal, group: Material}}
- {id: uniform_2, type: uniform, params: {colorswitch: false, outputcolor: [0.65999997, 0.65999997, 0.65999997, 1]}}
- {id: output_3, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: uniform_2}, params: {label: Roughness, group: Material}}
- {id: uniform_3, type: uniform, params: {colorswitch: false}}
- {id: output_4, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: uniform_3}, params: {label: Metallic, group: Material}}
