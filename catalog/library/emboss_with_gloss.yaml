name: emboss_with_gloss
kind: library
package: sbs://emboss_with_gloss.sbs
graph: emboss_with_gloss
label: Emboss with Gloss
category: filter
doc: Lights a colour image by a heightmap like Emboss and adds a glossy highlight on the lit slopes.
note: >-
  The atomic Emboss lighting (slopes of Height by backward differences times Intensity x size /
  256, the light travelling along LightAngle turns as in Emboss (0 comes from the left): lit slopes add HighlightColor, unlit ones pull towards
  ShadowColor) plus our gloss term Gloss x 2 x min(lit, 1)^2 x HighlightColor. Designer's gloss
  shaping is not public [uncertain]. Alpha passes through.
inputs:
  - {name: Source, type: color, primary: true, doc: "Colour to light; unconnected is black"}
  - {name: Height, type: gray, doc: "Heightmap giving the relief; unconnected is flat"}
outputs:
  - {name: Emboss_With_Gloss, type: color, doc: "The lit image"}
params:
  - {name: HighlightColor, type: float4, default: [1, 1, 1, 1], min: 0, max: 1,
     doc: "Colour added on the slopes facing the light"}
  - {name: ShadowColor, type: float4, default: [0, 0, 0, 1], min: 0, max: 1,
     doc: "Colour the slopes facing away tend to"}
  - {name: Gloss, type: float, default: 0.25, min: 0, max: 1,
     doc: "Strength of the glossy highlight"}
  - {name: Intensity, type: float, default: 5, min: 0, max: 50,
     doc: "Relief strength"}
  - {name: LightAngle, type: float, default: 0, min: 0, max: 1,
     doc: "Direction the light travels, in turns (0 comes from the left)"}
