-- Ions escaping at the layer's boundaries: eps' = 0 (no diffusion barrier: flux leaves
-- through the surface) and the cloud edge close in (3 z_inf), so ions drift past the last
-- neutrals and leave with their flux (sph_edge_ions = escape, the default). Frames in the
-- full layout show the particle strip with the escaping ions marked and trailed; every
-- output prints how many ions have left and how much flux went with them.
set("ion_c_prime", 0)
set("sph_cloud_edge", 3.0)
set("sph_particles", 600)
solver("sph")
frame_units("tilde")
for k = 1, 10 do
  advance_to(0.05 * k)
  local d = diagnostics()
  print(string.format("t~ = %.2f: ions escaped %d, flux escaped %.3g of %.3g",
        time(), d.escaped, d.flux_escaped, d.flux_carried + d.flux_escaped))
  frame(string.format("escape_%02d.png", k), "full")
end
