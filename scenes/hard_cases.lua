-- The hard cases of the stability tests (issue 3): eps' = 0 (no diffusion barrier, ions can
-- be bared at the edge) and a strong field alpha0 = 4. Each run either finishes or stops
-- with a message naming the cause; the scene reports which.
local function try(name, settings, t_end)
  for k, v in pairs(settings) do set(k, v) end
  solver("sph")
  local ok, err = pcall(advance_to, t_end)
  local d = diagnostics()
  if ok then
    print(string.format("%s: finished at t~ = %.3g after %d steps, %d bared ions", name, time(), d.steps, d.bared_events))
  else
    print(string.format("%s: stopped at t~ = %.3g: %s", name, time(), tostring(err):match("^[^\n]*")))
  end
  write_profile(name .. ".csv")
end
try("eps_prime_zero", {ion_c_prime = 0, sph_particles = 400}, 1.05)
try("alpha0_4", {ion_c_prime = 4e-44, alpha0 = 4, sph_particles = 400}, 1.05)
