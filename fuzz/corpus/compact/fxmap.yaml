graph: fx
nodes:
- {id: f, type: fx_custom, interface: {kind: atomic, filter: fxmaps, outputs: {output: gray}}, fxmap: {n: 3, quadrant: {}, out: [{iterate: {numberadded: 8}, out: [{n: 0, quadrant: {opacity: {float: 0.75}, patternrotation: "=mul(get_float1('$number'), 0.1)", patternsize: [0.5, 0.5], patterntype: disc}}, ~]}, "@1", "@0", ~]}, fxmap_detached: [{n: 2, switch: {custom: {string: x}, switch: true}}]}
