function xy = plate_grid (P, nu, nv)
% xy = plate_grid (P, nu, nv): nu chordwise x nv spanwise points on the plate of
% paper_plate (P), inset 5 % of the chord from the edges, spanwise rows at y = span/nv ...
% span (none on the clamped root).
  [u, v] = ndgrid ((1:nu) / (nu + 1) * 0.9 + 0.05, (1:nv) / nv);
  le = P.corners(4, 1) * v(:);                   % leading edge x at y = v * span
  chord = P.root_chord + (P.tip_chord - P.root_chord) * v(:);
  xy = [le + u(:) .* chord, v(:) * P.span];
end
