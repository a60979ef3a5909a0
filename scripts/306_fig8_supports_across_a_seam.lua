-- 306: the paper's Fig. 8 — simulation nodes spread uniformly over the surface, the parametric plane, and
-- the supports of two nodes on either side of a seam: a torus's fundamental rectangle is glued to itself
-- along θ1 = 0 ≡ P, and the supports of the nodes next to that seam reach across it, so the two nodes
-- share cloud points although they sit at opposite ends of the rectangle (paper §4.2: no node is duplicated
-- on a seam).
--   pointshell scripts/306_fig8_supports_across_a_seam.lua
-- Image: 306_cells.png
-- Image: 306_supports.png
local c = ps.shapes.torus{R = 2, r = 1, n = 6000}
local p = ps.parameterize(c)
local s = ps.shell(p, {nodes = 300, nonlinear = false})
local nodes = s:nodes()

-- θ1 extent of the rectangle, and the two nodes nearest its left and right sides on the middle row.
local lo, hi, mid2 = math.huge, -math.huge, 0
for _, n in ipairs(nodes) do
  lo, hi = math.min(lo, n.theta[1] - n.cell_size / 2), math.max(hi, n.theta[1] + n.cell_size / 2)
  mid2 = mid2 + n.theta[2] / #nodes
end
local left, right, dl, dr = 1, 1, math.huge, math.huge
for i, n in ipairs(nodes) do
  local d2 = math.abs(n.theta[2] - mid2)
  local a, b = (n.theta[1] - lo) + d2, (hi - n.theta[1]) + d2
  if a < dl then left, dl = i, a end
  if b < dr then right, dr = i, b end
end
local phi_l, phi_r = s:shape_function(left), s:shape_function(right)
local shared = 0
for i = 1, c:count() do
  if phi_l[i] ~= 0 and phi_r[i] ~= 0 then shared = shared + 1 end
end
local nl, nr = nodes[left], nodes[right]
print(string.format("%d nodes; rectangle theta1 in [%.3f, %.3f]; node %d at %.3f and node %d at %.3f (theta1), "
                    .. "supports %.3f and %.3f wide: %d cloud points in both supports", #nodes, lo, hi, left,
                    nl.theta[1], right, nr.theta[1], 2 * nl.half_width[1], 2 * nr.half_width[1], shared))
assert(nl.theta[1] - nl.half_width[1] < lo and nr.theta[1] + nr.half_width[1] > hi, "both supports cross the seam")
assert(shared > 0, "the supports of the nodes on both sides of the seam must overlap across it")

-- Nodes uniform on the surface (Fig. 8a): where λ is large (the outer equator, λ up to 3 times the inner
-- one) the quadtree cells are smaller in the parameter plane.
local pmin, pmax = math.huge, 0
for _, n in ipairs(nodes) do
  pmin, pmax = math.min(pmin, n.cell_size), math.max(pmax, n.cell_size)
end
print(string.format("node cells in the parameter plane: %.4f to %.4f", pmin, pmax))
assert(pmax / pmin >= 2, "the quadtree refines where λ is large (cells of at least two sizes)")

ps.render(s, {file = "out/306_cells.png", view = "domain", cells = true, colorbar = false, width = 900, height = 500,
              title = string.format("Fig. 8a: %d nodes, denser where the conformal factor is large", #nodes)})
ps.render(s, {file = "out/306_supports.png", view = "domain", supports = {left, right}, colorbar = false, width = 900,
              height = 500,
              title = "Fig. 8b-c: the parametric plane and two supports across its seam"})
