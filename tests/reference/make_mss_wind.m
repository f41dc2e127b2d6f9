% Generator of tests/reference/mss_wind.json (contains no MSS code).
% Run outside the project, next to copies of MSS LIBRARY/environment/isherwood72.m and
% blendermann94.m (MSS commit 736a3d1, unmodified):  octave-cli make_mss_wind.m
% Every call is made with one scalar angle (isherwood72's wrap to [0, 180] deg is scalar).
1;
function s = num(x)
  if isnan(x) s = 'null'; else s = sprintf('%.17g', x); end
end
function s = vec(v)
  v = v(:)'; c = arrayfun(@num, v, 'UniformOutput', false); s = ['[' strjoin(c, ', ') ']'];
end

ships = { [100 30 900 300 100 100 50 2],  ... % exWindForce.m's ship
          [250 40 3000 900 500 400 130 1], ...
          [60 12 500 150 200 150 28 0] };
Vr = 15;
deg_main = [0:10:180, -180:6.5:180];
deg_edge = [190 215.5 270 333 359];   % (180, 360) deg: MSS gives tauY, tauN the sign of +gamma
fid = fopen('mss_wind.json', 'w');
fprintf(fid, '{\n "source": {"mss_repository": "https://github.com/cybergalactic/MSS", ');
fprintf(fid, '"mss_commit": "736a3d128ccd5ecb3736eba231bbf046de7bdafa", "octave_version": "%s", ', version());
fprintf(fid, '"generated": "%s", "number_format": "%%.17g", ', datestr(now, 'yyyy-mm-dd'));
fprintf(fid, '"mss_files": "LIBRARY/environment/isherwood72.m, blendermann94.m, unmodified"},\n');
fprintf(fid, ' "how": "tests/reference/make_mss_wind.m run in GNU Octave (octave-cli) in a scratch directory next to copies of the two MSS files; one call per scalar angle; only the numbers are kept",\n');
fprintf(fid, ' "schema": "cases[name] is a list of {args, out}; args in MSS order; out = [tau_w (3), CX, CY, CN] for isherwood72 and [tau_w (3), CX, CY, CK, CN] for blendermann94; angles in rad",\n');
fprintf(fid, ' "functions": {"isherwood72": "[tau_w, CX, CY, CN] = isherwood72(gamma_r, V_r, Loa, B, ALw, AFw, A_SS, S, C, M)", "blendermann94": "[tau_w, CX, CY, CK, CN] = blendermann94(gamma_r, V_r, AFw, ALw, sH, sL, Loa, vessel_no)"},\n');
fprintf(fid, ' "cases": {\n  "isherwood72": [\n');
first = true;
for k = 1:numel(ships)
  p = ships{k};
  for d = deg_main
    g = deg2rad(d);
    [tau, CX, CY, CN] = isherwood72(g, Vr, p(1), p(2), p(3), p(4), p(5), p(6), p(7), p(8));
    if ~first fprintf(fid, ',\n'); end; first = false;
    fprintf(fid, '   {"args": %s, "out": %s}', vec([g Vr p]), vec([tau(:)' CX CY CN]));
  end
end
fprintf(fid, '\n  ],\n  "blendermann94": [\n');
geoms = { [160.7 434.8 5.1 1.48 55.0], [400 1800 9.0 -4.0 150] };  % AFw ALw sH sL Loa
first = true;
for k = 1:numel(geoms)
  q = geoms{k};
  for vessel = 1:17
    for d = 0:7.5:180
      g = deg2rad(d);
      [tau, CX, CY, CK, CN] = blendermann94(g, Vr, q(1), q(2), q(3), q(4), q(5), vessel);
      if ~first fprintf(fid, ',\n'); end; first = false;
      fprintf(fid, '   {"args": %s, "out": %s}', vec([g Vr q vessel]), vec([tau(:)' CX CY CK CN]));
    end
  end
end
fprintf(fid, '\n  ]\n },\n "edge_cases": {\n  "isherwood72": [\n');
first = true;
p = ships{1};
for d = deg_edge
  g = deg2rad(d);
  [tau, CX, CY, CN] = isherwood72(g, Vr, p(1), p(2), p(3), p(4), p(5), p(6), p(7), p(8));
  if ~first fprintf(fid, ',\n'); end; first = false;
  fprintf(fid, '   {"args": %s, "out": %s}', vec([g Vr p]), vec([tau(:)' CX CY CN]));
end
fprintf(fid, '\n  ],\n  "blendermann94": [\n');
first = true;
q = geoms{1};
for vessel = [4 11 15]
  for d = [-150 -90 -45 -10]     % negative angles: MSS's CN is not odd in gamma
    g = deg2rad(d);
    [tau, CX, CY, CK, CN] = blendermann94(g, Vr, q(1), q(2), q(3), q(4), q(5), vessel);
    if ~first fprintf(fid, ',\n'); end; first = false;
    fprintf(fid, '   {"args": %s, "out": %s}', vec([g Vr q vessel]), vec([tau(:)' CX CY CK CN]));
  end
end
fprintf(fid, '\n  ]\n }\n}\n');
fclose(fid);
