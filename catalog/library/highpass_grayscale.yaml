name: highpass_grayscale
kind: library
package: sbs://highpass_grayscale.sbs
graph: highpass_grayscale
label: Highpass Grayscale
category: filter
doc: Keeps the fine detail and flattens the large-scale changes around 50% gray, like Photoshop's high pass.
note: >-
  out = clamp(x - box_blur(x, Radius) + 0.5) with the atomic box blur (half-width Radius x width
  / 256 pixels), not Blur HQ (library_nodes.md §2). Alpha passes through in the colour version.
inputs:
  - {name: Source, type: gray, primary: true, doc: "Image to filter; unconnected reads as black"}
outputs:
  - {name: Highpass, type: gray, doc: "Detail centred on 0.5"}
params:
  - {name: Radius, type: float, default: 6, min: 0, max: 64, hard_min: 0,
     doc: "Size of the detail kept, in pixels of a 256 px image; larger keeps coarser detail"}
versions:
  - id: shared_package
    package: sbs://highpass.sbs
    source: >-
      corpus: frugbug/sd-nodes-fj@b4245bec grunge_master/grunge_master.sbs; frugbug/sd-nodes-fj@b4245bec
      highpass_hq/highpass_hq.sbs
