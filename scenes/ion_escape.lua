-- Ions escaping at the layer's boundaries (docs/ion-escape.md): eps' = 0 (no diffusion
-- barrier: flux leaves through the surface) and the cloud edge close in (3 z_inf), so ions
-- drift past the last neutrals and leave with their flux (sph_edge_ions = escape, the
-- default). Frames in the full layout: the particle strip with the escaped ions (diamonds)
-- flying on outward with their trails, escape counters by side, the escape history, and one
-- followed ion ringed on every panel; its history is written to follow_ion.csv.
set("ion_c_prime", 0)
set("sph_cloud_edge", 3.0)
set("sph_particles", 600)
solver("sph")
frame_units("tilde")
-- ion 14: the seventh cloud ion from the z < 0 edge (N = 600); it leaves at t~ = 0.19, so the
-- frames show its approach, its escape and its flight (follow("outermost") takes the first)
local id = follow(14)
for k = 1, 10 do
  advance_to(0.05 * k)
  local d = diagnostics()
  print(string.format("t~ = %.2f: ions escaped %d, flux escaped %.3g of %.3g",
        time(), d.escaped, d.flux_escaped, d.flux_carried + d.flux_escaped))
  frame(string.format("escape_%02d.png", k), "full")
end
local h = follow_history("follow_ion.csv")
print(string.format("ion %d: %d samples, last state %s at t~ = %.4g", id, #h, h[#h].state, h[#h].t))
