classdef Model < handle
  % spacearm.Model: a robot loaded from URDF, on the spacearm C library.
  %
  %   m = spacearm.Model('robots/ets7.urdf')
  %   m = spacearm.Model(file, 'strict', true, 'repair', false, ...
  %                      'base_frame', 'link', 'base_body', [mass, com(3), inertia(9)])
  %   m = spacearm.Model(file, 'root', 'planar')   % or 'fixed' ('free' is the default)
  %   m = spacearm.Model(urdf_text, 'string', true)
  %
  % States are world frame (docs/CONVENTIONS.md): x = [r_b; Q_b; q] with
  % the quaternion Q_b = [w; x; y; z] (7 + nq entries), nu = [v_b; w_b; qd]
  % (6 + nv entries; [] for a state at rest). On a planar root (an
  % air-bearing table, docs/CONVENTIONS.md "Root joint") nu = [xd_b; yd_b;
  % psid_b; qd] (3 + nv), on a fixed root nu = qd: nnu = nbase + nv, and H,
  % c, rnea, aba, momentum (nbase) and J_b (6 x nbase) are the root's, as
  % `spacearm eval --root`; x keeps 7 + nq entries (the base pose where
  % the root holds it). Matrices are as in SpaceDyn:
  % H = calc_hh, c and rnea = r_ne, aba = f_dyn, generalized_jacobian =
  % calc_gj; frames are given by name. Errors are `spacearm:error` with the
  % library's one-line message.
  properties (SetAccess = private)
    nq      % joint position coordinates
    nv      % joint velocity coordinates
    nbase   % m_b, the base's velocity coordinates: 6 (free), 3 (planar), 0 (fixed)
    nx      % length of x, 7 + nq
    nnu     % length of nu, nbase + nv
    root    % the root joint: 'free', 'planar' or 'fixed'
    joint_names
    q_names     % a name per joint configuration coordinate (nq)
    v_names     % a name per joint velocity coordinate (nv)
    base_names  % the names of nu's base entries (nbase): vx, vy, vz, wx, wy, wz
    frame_names
    warnings
    total_mass
  end
  properties (Access = private)
    h = 0
  end
  methods
    function obj = Model(source, varargin)
      p = inputParser;
      p.FunctionName = 'spacearm.Model';
      p.addParameter('strict', false);
      p.addParameter('repair', false);
      p.addParameter('base_frame', '');
      p.addParameter('base_body', []);
      p.addParameter('string', false);
      p.addParameter('root', 'free');
      p.parse(varargin{:});
      o = p.Results;
      obj.h = spacearm_mex('load', source, double(o.string), double(o.strict), ...
                           double(o.repair), o.base_frame, double(o.base_body(:)'), o.root);
      s = spacearm_mex('sizes', obj.h);
      obj.nq = s(1); obj.nv = s(2); obj.nbase = s(3); obj.nx = s(4); obj.nnu = s(5);
      obj.root = spacearm_mex('root', obj.h);
      obj.joint_names = spacearm_mex('joint_names', obj.h);
      obj.q_names = spacearm_mex('q_names', obj.h);
      obj.v_names = spacearm_mex('v_names', obj.h);
      obj.base_names = spacearm_mex('base_names', obj.h);
      obj.frame_names = spacearm_mex('frame_names', obj.h);
      obj.warnings = spacearm_mex('warnings', obj.h);
      obj.total_mass = spacearm_mex('mass', obj.h);
    end
    function delete(obj)
      if obj.h > 0
        spacearm_mex('free', obj.h);
        obj.h = 0;
      end
    end
    function h = mex_handle(obj)
      % The gateway's handle of this model (for spacearm_mex; urdf2lp).
      h = obj.h;
    end
    function id = frame(obj, name)
      % The library's index of the frame (URDF link) `name`.
      id = spacearm_mex('frame', obj.h, name);
    end
    function set_gravity(obj, g)
      % Uniform gravity (3, world, m/s^2) for c, rnea, aba and step.
      spacearm_mex('gravity', obj.h, double(g(:)));
    end
    function set_wrenches(obj, frames, W)
      % External wrenches: frames a cell of names, W 6 x k ([force; torque], world).
      ids = cellfun(@(f) obj.frame(f), frames);
      spacearm_mex('wrenches', obj.h, double(ids), double(W));
    end
    function r = center_of_mass(obj, x, nu)
      r = spacearm_mex('com', obj.h, x, nu);
    end
    function H = crba(obj, x, nu)
      % H, the generalized inertia (nnu x nnu), SpaceDyn's calc_hh.
      H = spacearm_mex('crba', obj.h, x, nu);
    end
    function c = nonlinear_effects(obj, x, nu)
      % c, velocity and gravity terms (nnu): rnea at zero acceleration.
      c = spacearm_mex('c', obj.h, x, nu);
    end
    function f = rnea(obj, x, nu, nu_dot)
      % [F_b; T_b; tau] for nu_dot (T_b about the base origin), SpaceDyn's r_ne.
      f = spacearm_mex('rnea', obj.h, x, nu, nu_dot);
    end
    function a = aba(obj, x, nu, tau, base_wrench)
      % nu_dot for the joint torques tau (and [F_b; T_b]), SpaceDyn's f_dyn.
      if nargin < 5, base_wrench = []; end
      a = spacearm_mex('aba', obj.h, x, nu, tau, base_wrench);
    end
    function p = momentum(obj, x, nu, about)
      % [P; L], L about the base origin ('base', default) or the CoM ('com');
      % [P_x; P_y; L_z] on a planar root, [] on a fixed one.
      if nargin < 4, about = 'base'; end
      p = spacearm_mex('momentum', obj.h, x, nu, double(strcmp(about, 'com')));
    end
    function [p, R] = frame_pose(obj, x, name)
      % Origin (3) and world-from-frame rotation (3 x 3) of a frame.
      [p, R] = spacearm_mex('pose', obj.h, x, [], obj.frame(name));
    end
    function [Jb, Jm] = frame_jacobian(obj, x, name)
      % J_b (6 x nbase) and J_m (6 x nv), rows linear then angular.
      [Jb, Jm] = spacearm_mex('jacobian', obj.h, x, [], obj.frame(name));
    end
    function G = generalized_jacobian(obj, x, name)
      % J* = J_m - J_b H_b^-1 H_bm (6 x nv), SpaceDyn's calc_gj.
      G = spacearm_mex('gj', obj.h, x, [], obj.frame(name));
    end
    function qd = reactionless_rates(obj, x, xi, kind)
      % Eq. 10: qd = P xi, kind 'attitude' (default, H~_wm; on a planar root
      % the yaw-only H~_wz,m) or 'full' (H_bm; a planar root's x, y, wz rows).
      % On a fixed root P = E.
      if nargin < 4, kind = 'attitude'; end
      qd = spacearm_mex('reactionless', obj.h, x, [], spacearm.Model.kind(kind), xi);
    end
    function P = rns_projector(obj, x, kind)
      % The RNS projector P = E - H+ H (nv x nv), kind 'attitude' or 'full'.
      if nargin < 3, kind = 'attitude'; end
      P = spacearm_mex('projector', obj.h, x, [], spacearm.Model.kind(kind));
    end
    function qd = general_rates(obj, x, c_m, xi, kind)
      % Eq. 9: qd = H+ C_m + P xi (C_m: 3 for 'attitude', 6 for 'full').
      if nargin < 5, kind = 'attitude'; end
      qd = spacearm_mex('general', obj.h, x, [], spacearm.Model.kind(kind), c_m, xi);
    end
    function qd = suppression_rates(obj, x, G, delta_x_b, xi, kind)
      % Eq. 11, qd = H+ G delta_x_b, or with xi (not []) eq. 12, + P xi.
      if nargin < 5, xi = []; end
      if nargin < 6, kind = 'attitude'; end
      qd = spacearm_mex('suppression', obj.h, x, [], spacearm.Model.kind(kind), G, delta_x_b, xi);
    end
    function qd = task_rates(obj, x, name, task_rate, space, solver, param)
      % Eqs. 16 ('linear') and 17 ('angular'): [H~_wm; J] qd = [0; task_rate];
      % solver 'inverse' (default), 'adjoint' (param k_max), 'dls' (param
      % lambda) or 'pinv'.
      if nargin < 5, space = 'linear'; end
      if nargin < 6, solver = 'inverse'; end
      if nargin < 7, param = 0; end
      solvers = {'inverse', 'adjoint', 'dls', 'pinv'};
      k = find(strcmp(solver, solvers)) - 1;
      if isempty(k), error('spacearm:error', 'unknown solver `%s` (inverse, adjoint, dls, pinv)', solver); end
      qd = spacearm_mex('task', obj.h, x, [], obj.frame(name), double(strcmp(space, 'angular')), ...
                        task_rate, k, param);
    end
    function set_flexible_base(obj, K, D, mask, rest, gravity)
      % Puts the robot on a flexible base for flex_step: K_b, D_b (6 x 6,
      % rest frame, [x y z roll pitch yaw]), mask (6 flags, [] = all free),
      % rest pose [r; Q] (7, [] = origin), gravity (3, [] = zero).
      if nargin < 4, mask = []; end
      if nargin < 5, rest = []; end
      if nargin < 6, gravity = []; end
      spacearm_mex('flex', obj.h, double(K), double(D), double(mask), double(rest), double(gravity));
    end
    function y = flex_step(obj, y, tau, dt)
      % One RK4 step of dt s of y = [x; nu] on the flexible base.
      y = spacearm_mex('flex_step', obj.h, y, tau, dt);
    end
    function D = derivative(obj, x, nu, key, varargin)
      % A derivative of `spacearm eval --derivatives` on the model's root:
      %   D = m.derivative(x, nu, 'dfd_dx', 'tau', tau)
      %   D = m.derivative(x, nu, 'dframe_pose_dx', 'frame', 'hand')
      % key: one of spacearm.Model.derivative_keys() (drne_dx, drne_dnu,
      % dfd_dx, dfd_dnu, dfd_dtau, dmomentum_dx, ...); options 'nu_dot'
      % (nnu, default zero), 'tau' (nv, default zero), 'frame' (a name, for
      % the frame keys). Tangent columns [dr_b; dtheta_b; dq] (free root),
      % [dx; dy; dpsi; dq] (planar), dq (fixed), or dnu_r, H_r's row order
      % (docs/CONVENTIONS.md, Derivatives); the model's gravity.
      p = inputParser;
      p.FunctionName = 'spacearm.Model.derivative';
      p.addParameter('nu_dot', []);
      p.addParameter('tau', []);
      p.addParameter('frame', '');
      p.parse(varargin{:});
      o = p.Results;
      f = -1;
      if ~isempty(o.frame), f = obj.frame(o.frame); end
      D = spacearm_mex('derivative', obj.h, x, nu, key, f, double(o.nu_dot(:)), double(o.tau(:)));
    end
    function [y1, A, B] = discrete_step(obj, y, tau, dt, method)
      % One discrete step of the free-floating robot (the Simulator's step,
      % spacearm_dynamics::discrete) from y = [x; nu_r] and its tangent
      % derivatives A = dx1/dx0 ((2 nnu)^2, the root's tangent: free
      % [dr_b; dtheta_b; dq; dv_b; dw_b; dqd], dtheta_b world, on the
      % left; planar [dx; dy; dpsi; dq; ...]) and B = dx1/dtau; method
      % 'rk4' (default) or 'semi-implicit'.
      if nargin < 5, method = 'rk4'; end
      [y1, A, B] = obj.discrete_call('discrete', y, tau, dt, method, nargout);
    end
    function [y1, A, B] = flex_discrete_step(obj, y, tau, dt, method)
      % As discrete_step, on the flexible base of set_flexible_base (its
      % spring-damper a base wrench of the state); on a masked base the
      % tangent is the free directions' only, [ds; dq; dsd; dqd].
      if nargin < 5, method = 'rk4'; end
      [y1, A, B] = obj.discrete_call('flex_discrete', y, tau, dt, method, nargout);
    end
    function [y, T] = simulate(obj, y, varargin)
      % A simulation by the library's one run specification (as `spacearm
      % simulate` and Python's Model.simulate), from y = [x; nu]:
      %   [y, T] = m.simulate(y0, 'law', 'pd', 'kp', 5, 'kd', 1, 'duration', 2, 'dt', 1e-3)
      % with the keys of `spacearm simulate --params` (law, duration, dt,
      % integrator, the law's parameters, base_wrench, ...), the model's
      % gravity and wrenches (set_gravity, set_wrenches; held by the torque
      % laws). y: the final state; T: (1 + numel(y)) x samples, column k =
      % [t_k; y_k].
      if mod(numel(varargin), 2)
        error('spacearm:error', 'simulate: give the parameters as name, value pairs');
      end
      keys = varargin(1:2:end); values = varargin(2:2:end);
      if nargout > 1
        [y, T] = spacearm_mex('simulate', obj.h, double(y(:)), keys, values);
      else
        y = spacearm_mex('simulate', obj.h, double(y(:)), keys, values);
      end
    end
    function y = step(obj, y, tau, dt)
      % One RK4 step of dt s of y = [x; nu] under the joint torques tau.
      y = spacearm_mex('step', obj.h, y, tau, dt);
    end
  end
  methods (Static)
    function k = derivative_keys()
      % The keys of `spacearm eval --derivatives` (the library's table).
      k = spacearm_mex('derivative_keys', 0);
    end
  end
  methods (Access = private)
    function [y1, A, B] = discrete_call(obj, cmd, y, tau, dt, method, nout)
      k = find(strcmp(method, {'rk4', 'semi-implicit'})) - 1;
      if isempty(k), error('spacearm:error', 'unknown step method `%s` (rk4, semi-implicit)', method); end
      A = []; B = [];
      switch max(nout, 1)
        case 1, y1 = spacearm_mex(cmd, obj.h, double(y(:)), double(tau(:)), dt, k);
        case 2, [y1, A] = spacearm_mex(cmd, obj.h, double(y(:)), double(tau(:)), dt, k);
        otherwise, [y1, A, B] = spacearm_mex(cmd, obj.h, double(y(:)), double(tau(:)), dt, k);
      end
    end
  end
  methods (Static, Access = private)
    function k = kind(name)
      switch name
        case 'attitude', k = 0;
        case 'full', k = 1;
        otherwise, error('spacearm:error', 'unknown RNS kind `%s` (attitude, full)', name);
      end
    end
  end
end
