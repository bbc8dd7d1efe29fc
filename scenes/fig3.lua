-- Paper Fig. 3: the two-fluid SPH (N = 1000, alpha0 = 1) magnetic field against z at t = 0
-- and 5.65e4 yr, with the finite-difference solution at both times as lines and the error
-- on the picture. Physics: isothermal two-fluid SPH (pressure, gravity eq. 25, drag, drift
-- eq. 24); the energy equation stays off.
set("sph_particles", 1000)
print("wrote " .. paper_figure(3, "fig3.png"))
solver("sph")  -- the run of the figure from t = 0, ready to evolve in the console or the window
