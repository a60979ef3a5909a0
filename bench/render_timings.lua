-- Benchmark (not a test): off-screen rendering time of a 200,000-point cloud at 1920×1080, first image (creates the GL context, compiles shaders) and later ones.
--   build/app/pointshell --verbose bench/render_timings.lua
local function bench(name, cloud, opts)
  for k = 1, 3 do
    opts.file = string.format("bench-out/render_%s_%d.png", name, k)
    local info = ps.render(cloud, opts)
    print(string.format("  %-28s image %d: %7.3f s  (%d points, %dx%d)", name, k, info.seconds, info.points,
                        info.width, info.height))
  end
end

local t0 = ps.clock()
local torus = ps.shapes.torus{R = 2, r = 1, n = 200000}
print(string.format("  generate 200,000-point torus: %7.3f s (not part of the render)", ps.clock() - t0))
bench("torus200k_1920x1080", torus, {width = 1920, height = 1080, color = "z", title = "200,000 points"})
bench("torus200k_1024x768", torus, {width = 1024, height = 768, color = "x"})
