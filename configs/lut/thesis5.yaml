# The thesis's own five reference layers, otherwise the default bake's grid (configs/lut/default.yaml):
#   skyrender bake --config configs/lut/thesis5.yaml --out thesis5.lut
# Not shipped; docs/thesis-model.md ("Layers") measures it against the default: between its layers,
# at 3 km, the sky's median luminance error is 20 %. Every key:
#   layers_km        the reference layers: observer altitudes whose skies are simulated and fitted
#                    (the thesis's five); the model interpolates between them (0..30 km).
#   turbidities      docs/spec/reference-atmosphere.md's T, strictly increasing, covering 1.5..10.
#   sun_zeniths_deg  sun zenith angles at the observer, strictly increasing, 0..96; denser near the
#                    horizon, where the sky changes fastest with the sun.
#   directions       thesis271 (the thesis's sky map) or dense (remapped zenith down to the
#                    geometric horizon, 476 directions over half the azimuths).
#   horizon_mapping  remapped-zenith (theta' = theta 90 / (90 + dip)) or cosine-offset
#                    (cos theta + sin dip): how the Perez gradation term sees the horizon.
#   source           reference (the spectral solver) or synthetic (a known Perez sky, for tests).
#   synthetic_noise  relative noise of the synthetic source (0 = exact).
layers_km: [0, 6, 12, 20, 30]
turbidities: [1.5, 2, 2.5, 3, 4, 6, 8, 10]
sun_zeniths_deg: [0, 10, 20, 30, 40, 50, 60, 65, 70, 75, 80, 83, 86, 88, 89, 90, 92, 94, 96]
directions: thesis271
horizon_mapping: remapped-zenith
source: reference
