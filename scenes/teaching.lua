-- Teaching demonstration: the field leaks out of the layer by ambipolar diffusion; halfway
-- through, the ionisation is lowered fourfold (ion_c / 4), the ions couple less to the
-- neutrals and the field visibly diffuses faster. The caption is the log line on the frame.
-- A 20-minute lecture with it (the window, the time slider, the console): docs/teaching.md,
--   adlayer view teaching --speed 0.05 --paused --out out/lecture
set("sph_particles", 400)
solver("sph")
reference("fd")
movie_start("teaching.mp4", 10, "full", 0.02)  -- a frame every 0.02 t~ until movie_stop()
log("ambipolar diffusion at the normal ionisation")
advance_to(0.2)
frame("before.png", "full")
log("ionisation lowered 4x: ions slip through the neutrals faster, the field diffuses faster")
set("ion_c", get("ion_c") / 4)
advance_to(0.4)
frame("after.png", "full")
print("movie frames: " .. movie_stop())
