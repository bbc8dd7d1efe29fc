-- Thermal phases of the paper's layer (paper section 3, eq. 28; Nejad-Asghar 2007):
-- the isobaric energy equation with line, gas-grain, cosmic-ray and ambipolar heating
-- evolved on top of the quasi-static isothermal dynamics. Prints where Field's isobaric
-- criterion flags the layer unstable; the frames show T with the unstable stretches shaded,
-- and the profiles carry T and every rate as extra columns.
set("energy_equation", true)
solver("fd")
for _, t in ipairs({0.1, 0.5, 1, 2, 5}) do
  advance_to(t)
  local d = diagnostics()
  print(string.format("t~ = %-4g (%.3g yr): T_c = %.2f K, T in [%.2f, %.2f] K, %d unstable points in the cloud%s",
        time(), time_yr(), d.T_c, d.T_min, d.T_max, d.unstable_points_in_cloud,
        d.innermost_unstable_z >= 0 and string.format(", innermost at z~ = %.2f", d.innermost_unstable_z) or ""))
  write_profile()
  frame(string.format("thermal_t%g.png", t))
end
