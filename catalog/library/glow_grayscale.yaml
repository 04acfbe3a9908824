name: glow_grayscale
kind: library
package: sbs://glow_grayscale.sbs
graph: glow_grayscale
label: Glow Grayscale
category: filter
doc: An outer glow around the bright shapes of a (black and white) mask, in Glow_Color.
note: >-
  Ours after the documented behaviour: the input's value is
  blurred by Blur HQ of Glow_Size, scaled by 2 x Glow_Amount, cut where the input is above
  Clear_Amount (so the glow stays outside the shapes; a soft step of width 1/8) and screened
  over the input in Glow_Color (its luma in this grayscale version). Designer's graph is not public
  [uncertain]. Wraps at the borders.
inputs:
  - {name: Source, type: gray, primary: true, doc: "Black and white mask; unconnected is black"}
outputs:
  - {name: Glow, type: gray, doc: "Input with the glow added"}
params:
  - {name: Glow_Amount, type: float, default: 0.5, min: 0, max: 1, doc: "Opacity of the glow"}
  - {name: Clear_Amount, type: float, default: 0.5, min: 0, max: 1,
     doc: "Input level above which the glow is cut off (keeps it outside the shapes)"}
  - {name: Glow_Size, type: float, default: 10, min: 0, max: 20, hard_min: 0,
     doc: "How far the glow reaches, in pixels of a 256 px image"}
  - {name: Glow_Color, type: float4, default: [1, 1, 1, 1], min: 0, max: 1,
     doc: "Colour of the glow (its luma counts here)"}
versions:
  - id: shared_package
    package: sbs://glow.sbs
    source: >-
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
