-- Totals over a fractured shell's updates, shared by the fracture scenarios:
--   local totals = dofile(<dir of this file> .. "/fracture_totals.lua")
--   local crossings, cpu, started, frames = totals(s)
-- seam crossings, CPU seconds of the fracture frames, cracks started, and the frames (s:fracture_frames()).
return function(s)
  local frames = s:fracture_frames()
  local crossings, cpu, started = 0, 0, 0
  for _, f in ipairs(frames) do
    crossings = crossings + f.seams_crossed
    cpu = cpu + f.cpu_seconds
    started = started + f.initiated
  end
  return crossings, cpu, started, frames
end
