function time_spacedyn(calls)
  % Times calc_hh, r_ne, f_dyn and f_dyn_rk2 on ETS-VII (tests/ets7_lp.m) per call,
  % with whichever SpaceDyn-compatible functions are first on the path:
  % spacearm's (bindings/matlab/spacedyn) or plain Octave code such as
  % SpaceDyn v2r1's own. Reported in docs/PERFORMANCE.md. Usage:
  %   octave-cli --eval "addpath('bindings/matlab'); addpath('bindings/matlab/spacedyn'); \
  %                      addpath('bindings/matlab/tests'); time_spacedyn(20000)"
  %   octave-cli --eval "addpath('<SpaceDyn v2r1>'); addpath('bindings/matlab/tests'); time_spacedyn(200)"
  if nargin < 1, calls = 10000; end
  global Ez Gravity d_time
  Ez = [0; 0; 1]; Gravity = [0; 0; 0]; d_time = 0.002;
  LP = ets7_lp();
  SV = init_SV(LP);
  SV.q = [0.1; -0.4; 0.6; 0.2; -0.3; 0.5]; SV.qd = [0.05; -0.04; 0.06; 0.08; -0.05; 0.07];
  SV.v0 = [0.01; -0.02; 0.005]; SV.w0 = [0.002; -0.001; 0.003];
  SV.vd0 = [0.1; 0; -0.2]; SV.wd0 = [0.01; 0.03; -0.02]; SV.qdd = [0.3; -0.1; 0.2; 0; 0.4; -0.5];
  SV.tau = [1; -2; 0.5; 0.3; -0.1; 0.2];
  SV = calc_aa(LP, SV); SV = calc_pos(LP, SV);
  fprintf('calc_hh from %s\n', which('calc_hh'));
  names = {'calc_hh', 'r_ne', 'f_dyn', 'f_dyn_rk2'};
  fns = {@() calc_hh(LP, SV), @() r_ne(LP, SV), @() f_dyn(LP, SV), @() f_dyn_rk2(LP, SV)};
  for k = 1:numel(fns)
    f = fns{k};
    for i = 1:10, f(); end  % warm: the LP is converted and cached on the first call
    report(names{k}, f, calls);
  end
  report('empty', @() nothing(LP, SV), calls);
  fprintf('(empty: an Octave function of (LP, SV) doing nothing, the interpreter''s share)\n');
end

function report(name, f, calls)
  % Best of 3 rounds, wall clock (tic/toc) and this process's CPU time
  % (cputime: on a loaded box the wall clock includes waiting for a core).
  wall = inf; cpu = inf;
  for round = 1:3
    c0 = cputime; t0 = tic;
    for i = 1:calls, f(); end
    wall = min(wall, toc(t0) / calls);
    cpu = min(cpu, (cputime - c0) / calls);
  end
  fprintf('%-8s %9.2f us per call wall, %9.2f us CPU (best of 3 rounds of %d calls)\n', name, 1e6 * wall, 1e6 * cpu, calls);
end

function x = nothing(LP, SV)
  x = 0;
end
