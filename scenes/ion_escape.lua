-- Ions escaping at the layer's boundaries: eps' = 0 (no diffusion barrier: flux leaves
-- through the surface) and the cloud edge close in (3 z_inf), so ions drift past the last
-- neutrals. Frames in the full layout show the particle strip with trails of bared and
-- envelope ions; every output prints how many ions were bared or left the cloud.
-- Note: with the present SPH edge treatment, ions that pass the outermost cloud neutral are
-- frozen into the envelope (ringed, with trails) rather than bared; at these settings no
-- ion is bared yet (issue 3 tracks the outer boundary of the SPH).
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
