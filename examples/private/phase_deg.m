function p = phase_deg (h)
  % phase of a frequency response in degrees, unwrapped along frequency (no 360 jumps)
  p = 180 / pi * unwrap (angle (h(:)));
end
