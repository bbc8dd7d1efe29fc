-- Ions escaping at the layer's boundaries: eps' = 0 (no diffusion barrier: flux leaves
-- through the surface) and the cloud edge close in (3 z_inf), so ions drift past the last
-- neutrals. Frames in the full layout show the particle strip with trails of bared and
-- envelope ions; every output prints how many ions were bared or left the cloud.
set("ion_c_prime", 0)
set("sph_cloud_edge", 3.0)
set("sph_particles", 600)
solver("sph")
frame_units("tilde")
for k = 1, 10 do
  advance_to(0.05 * k)
  local d = diagnostics()
  print(string.format("t~ = %.2f: bared events %d, escaped %d, in the envelope %d, flux escaped %.3g",
        time(), d.bared_events, d.escaped, d.envelope, d.flux_escaped))
  frame(string.format("escape_%02d.png", k), "full")
end
