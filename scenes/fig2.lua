-- Paper Fig. 2: quasi-static finite-difference solution (Shu 1983), alpha0 = 1,
-- profiles of v_d and rho at t~ = 0, 3, 5, 10, 20. Physics: the ambipolar drift only
-- (quasi-static layer: no inertia, no energy equation).
set("alpha0", 1)
solver("fd")
for _, t in ipairs({0, 3, 5, 10, 20}) do
  advance_to(t)
  local d = diagnostics()
  print(string.format("t~ = %4g  rho_c~ = %.4f  B_c~ = %.4f  flux = %.6f", time(), d.rho_c, d.B_c, d.flux))
  write_profile()
  frame()
end
print("wrote " .. paper_figure(2, "fig2.png"))
