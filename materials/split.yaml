# Held-out materials: the targets of inverse generation. They are never used as training data
# for any model (dataset preparation and training exclude them); everything else in materials/
# may be used for training. Ten materials spread over the families.
held_out:
- brick_herringbone
- wood_parquet
- stone_marble
- tiles_hexagonal
- ground_cracked_earth
- concrete_worn
- metal_rusted
- fabric_denim
- organic_moss
- scifi_panels
