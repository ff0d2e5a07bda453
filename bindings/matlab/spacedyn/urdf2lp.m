function LP = urdf2lp(file, varargin)
  % urdf2lp  SpaceDyn's link parameters LP of a URDF file (loaded by
  % spacearm, fixed links merged, so each link is one of spacearm's bodies).
  %
  %   LP = urdf2lp('robot.urdf')
  %   LP = urdf2lp(urdf_text, 'string', true)
  %
  % Link i is spacearm's body i (depth-first), its frame the joint-aligned
  % body frame (joint i at its origin, the axis along z, as SpaceDyn's):
  % Qi(:,i) the X-Y-Z angles of its frame in the parent's at q = 0, cc and
  % c0 from the centroids, m, inertia about the centroids in link axes. The
  % LP base frame is at the base centroid with the URDF root link's axes;
  % when the root link's origin is elsewhere, LP.base_origin (its position
  % in the LP base frame) lets lp2urdf write the same base frame back. End
  % points: each link's massless frame merged by a fixed joint with no
  % moving joint below (the last one if several), named in
  % LP.endpoint_names. A joint SpaceDyn cannot hold (planar, floating,
  % spherical) is an error `spacearm:error`.
  m = spacearm.Model(file, varargin{:});
  [parent, kind, T, R, mass, com, In, fbody, fT, fR, fend] = spacearm_mex('structure', m.mex_handle());
  n = numel(parent) - 1;
  if n < 1
    error('spacearm:error', 'urdf2lp: the robot has no moving joint (a SpaceDyn LP needs num_q >= 1)');
  end
  kinds = {'revolute', 'prismatic', 'planar', 'floating', 'spherical'};
  LP = struct();
  LP.num_q = n;
  LP.BB = parent(2:end);
  LP.SS = -eye(n);
  LP.S0 = double(LP.BB == 0);
  LP.J_type = repmat('R', 1, n);
  LP.c0 = zeros(3, n); LP.cc = zeros(3, n, n); LP.ce = zeros(3, n);
  LP.Qi = zeros(3, n); LP.Qe = zeros(3, n); LP.SE = zeros(1, n);
  LP.m0 = mass(1); LP.m = mass(2:end);
  LP.mass = sum(mass);
  LP.inertia0 = In(:, 1:3);
  LP.inertia = In(:, 4:end);
  for i = 1:n
    b = i + 1;
    switch kind(b)
      case 1, LP.J_type(i) = 'R';
      case 2, LP.J_type(i) = 'P';
      otherwise
        error('spacearm:error', 'urdf2lp: joint `%s` is %s: a SpaceDyn LP holds only revolute and prismatic joints', ...
              m.joint_names{i}, kinds{kind(b)});
    end
    p = LP.BB(i);
    LP.Qi(:, i) = xyz_angles(R(:, 3 * b - 2:3 * b));
    LP.cc(:, i, i) = -com(:, b);
    if p == 0
      LP.c0(:, i) = T(:, b) - com(:, 1);
    else
      LP.SS(p, i) = 1;
      LP.cc(:, p, i) = T(:, b) - com(:, p + 1);
    end
  end
  names = cell(1, n);
  for k = 1:numel(fbody)
    i = fbody(k);
    if fend(k) && i >= 1
      LP.SE(i) = 1;
      LP.ce(:, i) = fT(:, k) - com(:, i + 1);
      LP.Qe(:, i) = xyz_angles(fR(:, 3 * k - 2:3 * k));
      names{i} = m.frame_names{k};
    end
  end
  if any(LP.SE)
    LP.endpoint_names = names(LP.SE == 1);
  end
  if any(com(:, 1) ~= 0)
    LP.base_origin = -com(:, 1);
  end
end
