function P = paper_plate ()
% P = paper_plate (): every assumed value of the paper's trapezoidal plate in one place,
% shared by the plate examples (plate_three_shakers, plate_aero, plate_flutter,
% virtual_fft_test).  The paper (section 3.2 and 4) gives the planform, thickness,
% material, shakers 1-2 (Table 1) and the gains; the rest is ours and marked (assumed).

  % Planform [m]: root chord 1000 mm on y = 0 (clamped), tip chord 500 mm at span 500 mm
  % (paper).  Straight trailing edge at x = 1, leading edge swept back (assumed).
  P.root_chord = 1.0;
  P.tip_chord = 0.5;
  P.span = 0.5;
  P.corners = [0 0; 1.0 0; 1.0 0.5; 0.5 0.5];   % counter-clockwise; edge 1 = root
  P.thick = 0.008;                              % 8 mm (paper)
  P.E = 71e9; P.nu = 0.33; P.rho = 2700;        % aluminium alloy (assumed typical values)
  P.nx = 32; P.ny = 16;                         % FE mesh, MITC4 elements
  P.nmodes = 8;                                 % structural modes kept
  P.zeta = 0.01;                                % modal damping (assumed)

  % Shakers 1-2: Table 1; 3: a TV 51110-class exciter with values between the two
  % identified units (assumed).  Gains: paper, section 3.2.
  P.shaker_name = {'TIRA S 511-M (Table 1)', 'TIRA TV 51110-M (Table 1)', ...
                   'TV 51110-class (assumed)'};
  P.m_c = [0.153 0.238 0.200];                  % kg
  P.k_c = [6340.5 8439.8 7400];                 % N/m
  P.c_c = [2.056 3.048 2.5];                    % N s/m
  P.gain_db = [16.3 28.2 25.6];
  % Amplifier corner [Hz] of a(s) = s/(s + 2 pi fa): the paper says TIRA amplifiers are flat
  % above about 5 Hz, which puts the corner a decade lower (MB: ~0.1 Hz); fa = 5 Hz would
  % still add 7 deg of phase at 40 Hz and distort every controller (PAPER-NOTES, Eq. 2).
  P.fa = [0.5 0.5 0.5];
  P.m_sensor = 0.023;                           % Kistler 9712B250 force sensor [kg]
  % Excitation (shaker) points near the tip's leading and trailing edges and at
  % mid-span (assumed); the GFST applies the condensed aerodynamic forces here.
  P.xy_exc = [0.60 0.45; 0.95 0.45; 0.70 0.25];
  % Measurement (displacement) points of the GFST, two chordwise rows (assumed).
  P.xy_meas = [0.55 0.48; 0.78 0.48; 0.97 0.48; 0.35 0.30; 0.65 0.30; 0.95 0.30];

  % Aerodynamics: one CAERO1-like panel on the planform (DLM), incompressible flow
  % (the paper gives neither Mach number nor air density; assumed).
  P.panel = struct ('p1', [0 0 0], 'c1', P.root_chord, 'p4', [P.corners(4, 1) P.span 0], ...
                    'c4', P.tip_chord, 'nspan', 10, 'nchord', 10);
  P.mach = 0;
  P.b = 0.25 * (P.root_chord + P.tip_chord);    % reference semichord: half the mean chord
  P.rho_air = 1.225;                            % sea-level air [kg/m^3] (assumed)
end
