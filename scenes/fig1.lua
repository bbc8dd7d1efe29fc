-- Paper Fig. 1: the initial neutral density, ion density and drift velocity of the layer
-- (rho0 = 1.7e-14 kg/m^3, a = 0.3 km/s, alpha0 = 1), the out-of-cloud medium beyond
-- 4.5 z_inf shaded. Physics: the initial state only (eqs. 2, 20, 21); nothing is evolved.
print("wrote " .. paper_figure(1, "fig1.png"))
solver("fd")  -- the layer of the figure, ready to evolve in the console or the window
