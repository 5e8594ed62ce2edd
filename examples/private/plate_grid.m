function xy = plate_grid (P, nu, nv, inset)
% xy = plate_grid (P, nu, nv, inset): nu chordwise x nv spanwise points on the plate of
% paper_plate (P): chordwise from the leading to the trailing edge, inset by the chord
% fraction inset (default 0: on the edges), spanwise rows at y = span/nv ... span (none on
% the clamped root).  A grid that stops short of the edges leaves the leading edge, where
% the DLM loads peak, to the spline's extrapolation (plate_condensation.m).
  if nargin < 4
    inset = 0;
  end
  [u, v] = ndgrid (inset + (1 - 2 * inset) * (0:nu-1) / max (nu - 1, 1), (1:nv) / nv);
  le = P.corners(4, 1) * v(:);                   % leading edge x at y = v * span
  chord = P.root_chord + (P.tip_chord - P.root_chord) * v(:);
  xy = [le + u(:) .* chord, v(:) * P.span];
end
