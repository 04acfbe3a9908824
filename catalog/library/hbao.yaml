name: hbao
kind: library
package: sbs://hbao_2.sbs
graph: hbao
label: Ambient Occlusion (HBAO)
category: filter
doc: Horizon-based ambient occlusion of a heightmap; cavities darken, flat and raised areas stay white.
note: >-
  After diffmat's reconstruction (library_nodes.md §5): a 2x2 mip stack of the height; for each
  of `samples` directions and each level k the horizon slope (h_k(p + 2^(k+1) px dir) - h(p)) /
  2^(k+1) px, weighted by clamp(radius x 2^(L-k-1) - 1, 0, 1), keeps its running maximum s; the
  occlusion s d / sqrt((s d)^2 + 1) with d = height depth in pixels (height_depth x size, or
  height_depth_cm / surface_size x size in world units) is averaged over the directions and the
  output is 1 - that. Levels of weight 0 are skipped. gpu_optim [not implemented] is accepted and has no effect
  on the CPU engine; its default is [uncertain]. Wraps at the borders.
inputs:
  - {name: input, type: gray, primary: true, doc: "Heightmap; unconnected is flat (white result)"}
outputs:
  - {name: output, type: gray, doc: "Ambient occlusion (1 unoccluded)"}
params:
  - {name: use_world_units, type: bool, default: false,
     doc: "Use surface_size and height_depth_cm (centimetres) instead of height_depth"}
  - {name: height_depth, type: float, default: 0.1, min: 0, max: 1,
     doc: "Height of white relative to the image size; deeper gives darker occlusion"}
  - {name: surface_size, type: float, default: 300, min: 0, max: 1000, hard_min: 0,
     doc: "World units: width of the surface in cm"}
  - {name: height_depth_cm, type: float, default: 30, min: 0, max: 1000,
     doc: "World units: height of white in cm"}
  - {name: radius, type: float, default: 1, min: 0, max: 1,
     doc: "How far the horizon search reaches, as a fraction of half the image"}
  - {name: samples, type: int, default: 8, min: 4, max: 16, hard_min: 1, hard_max: 64,
     doc: "Number of directions searched (Designer offers 4, 8 or 16)"}
  - {name: gpu_optim, type: bool, default: false,
     doc: "Designer's GPU speed option; no effect here"}
