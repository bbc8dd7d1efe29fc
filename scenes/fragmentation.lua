-- The fragmenting layer (docs/fragmentation.md): the paper's layer in a box four of its
-- fastest-growing wavelengths long, seeded noise, run three ways at the same column:
-- no field (alpha0 = 0), frozen flux (alpha0 = 1, sph_drift = false) and ambipolar
-- diffusion (alpha0 = 1). For each: the number of condensations and their spacing against
-- the fastest-growing wavelength of the linear theory (linear_mode()), the time they take to
-- form against its growth rate, and each condensation's peak density and mass-to-flux ratio
-- against time. Frames: fragmentation_<case>_t<T>.png; the last case stays loaded.
-- Size: --set sph2d_particles=N on the command line keeps N (a lecture: 16384, the default
-- here; a paper: 65536).
local t_end = 2.4                      -- t~ of each run at most
local report_every = 0.2
local collapsed_rho = 30               -- a case ends when a condensation's peak rho~ passes this
                                       -- (isothermal condensations collapse without bound)
local noise = 0.02                     -- rms relative column amplitude of the seed
local formed_at = 2.0                  -- a condensation has formed: column 2x the mean

local cases = {
  {key = "nofield", name = "no field", alpha0 = 0, drift = false},
  {key = "frozen", name = "frozen flux", alpha0 = 1, drift = false},
  {key = "drift", name = "ambipolar diffusion", alpha0 = 1, drift = true},
}

-- the box: four fastest-growing wavelengths of the magnetised layer with the drift, the same
-- length in z~ for every case (sph2d_box is in each case's own z_inf = 1 + alpha0)
set("alpha0", 1)
set("sph_drift", true)
local reference = linear_mode()
local box_zt = 4 * reference.lambda_fastest
print(string.format("box L_x = %.1f z~ = 4 fastest-growing wavelengths of the magnetised "
                    .. "layer with the drift (k z_inf = %.3f, s = %.3f /t~)",
                    box_zt, reference.k_fastest_zinf, reference.s_fastest))

local summary = {}
for _, c in ipairs(cases) do
  set("alpha0", c.alpha0)
  set("sph_drift", c.drift)
  set("sph2d_particles", 16384)
  set("sph2d_box", box_zt / (1 + c.alpha0))
  set("sph2d_perturbation", "noise")
  set("sph2d_amplitude", noise)
  local lm = linear_mode()
  print(string.format("\n== %s: linear theory (%s) fastest lambda = %.2f z~ (k z_inf = %.3f), "
                      .. "s = %.3f /t~, %.1f wavelengths in the box",
                      c.name, lm.flux, lm.lambda_fastest, lm.k_fastest_zinf, lm.s_fastest,
                      box_zt / lm.lambda_fastest))
  solver("sph2d")
  local t_formed = nil
  local last = condensations()
  print("   t~   count  spacing(z~)  spacing/lambda  contrast  peak rho~ and mass-to-flux of each")
  local peak = 0
  local stop = get("sph2d_particles") < 8192 and report_every or t_end  -- small: a first look
  while time() < stop - 1e-9 and peak < collapsed_rho do
    advance(report_every)
    last = condensations()
    if not t_formed and last.contrast >= formed_at then t_formed = time() end
    local each = {}
    for _, k in ipairs(last.list) do
      peak = math.max(peak, k.peak_rho)
      each[#each + 1] = k.mass_to_flux and string.format("%.2f/%.2f", k.peak_rho, k.mass_to_flux)
                        or string.format("%.2f", k.peak_rho)
    end
    print(string.format("%6.2f %6d %11.2f %14.2f %9.2f  %s", time(), last.count, last.spacing,
                        last.spacing / lm.lambda_fastest, last.contrast, table.concat(each, " ")))
    frame(string.format("fragmentation_%s_t%.2f.png", c.key, time()), "map:density")
  end
  if c.alpha0 > 0 then
    frame(string.format("fragmentation_%s_B_t%.2f.png", c.key, time()), "map:B:ions:drift")
  end
  -- the seed's rms column amplitude grows as e^(s t) at the fastest rate: the time it takes
  -- to reach a contrast of formed_at (amplitude formed_at - 1), at the linear rate
  local t_linear = math.log((formed_at - 1) / noise) / lm.s_fastest
  summary[#summary + 1] = string.format(
      "%-20s %5d %9.2f %8.2f %12s %10.2f", c.name, last.count,
      last.count > 0 and box_zt / last.count or 0, lm.lambda_fastest,
      t_formed and string.format("%.2f", t_formed) or "not yet", t_linear)
  log(string.format("fragmentation %s: %d condensations, formed (contrast %.1f) at t~ = %s",
                    c.name, last.count, formed_at, t_formed and string.format("%.2f", t_formed) or "-"))
end

print("\ncase                 count  spacing  lambda_f  t formed(t~)  linear(t~)")
for _, line in ipairs(summary) do print(line) end
