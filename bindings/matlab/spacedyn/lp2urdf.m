function text = lp2urdf(LP, file, mode)
  % lp2urdf  Writes a URDF of a SpaceDyn link-parameter struct LP.
  %
  %   lp2urdf(LP, 'robot.urdf')      writes the file (and returns its text)
  %   text = lp2urdf(LP)             returns the URDF text only
  %
  % The URDF (docs/MIGRATION.md): link `base` carries the base body (m0,
  % inertia0, its frame at the base centroid with the base axes, or at
  % LP.base_origin from it when urdf2lp recorded one); link i (`link<i>`,
  % joint `joint<i>`, continuous for 'R', prismatic for 'P', axis z) has its
  % frame at joint i with SpaceDyn's link axes, rotated Rx Ry Rz(Qi(:,i))
  % from its parent's (rpy2dc(Qi)'), its centroid at -cc(:,i,i); each end
  % point (LP.SE(i) = 1, numbered in link order) is a massless link on a
  % fixed joint at ce(:,i) - cc(:,i,i) in link i's frame, rotated
  % rpy2dc(Qe(:,i))', named LP.endpoint_names{k} or `end<k>`.
  % A malformed LP is an error `spacearm:error` with a one-line message.
  if nargin < 2, file = ''; end
  internal = nargin >= 3 && strcmp(mode, 'internal');
  n = check_lp(LP);
  origin = zeros(3, 1);
  if isfield(LP, 'base_origin') && ~internal
    origin = LP.base_origin(:);
  end
  names = {};
  if isfield(LP, 'endpoint_names') && ~internal
    names = LP.endpoint_names;
  end
  L = {'<?xml version="1.0"?>', ...
       '<!-- Written by spacearm''s lp2urdf from a SpaceDyn LP struct (bindings/matlab/spacedyn). -->', ...
       '<robot name="spacedyn_lp">'};
  L{end + 1} = link_text('base', LP.m0, -origin, LP.inertia0);
  k = 0;
  for i = 1:n
    p = LP.BB(i);
    if p == 0
      parent = 'base'; xyz = LP.c0(:, i) - origin;
    else
      parent = sprintf('link%d', p); xyz = LP.cc(:, p, i) - LP.cc(:, p, p);
    end
    if LP.J_type(i) == 'P'
      kind = 'prismatic'; limit = '<limit lower="-1e6" upper="1e6" effort="1e12" velocity="1e6"/>';
    else
      kind = 'continuous'; limit = '';
    end
    L{end + 1} = sprintf(['  <joint name="joint%d" type="%s"><parent link="%s"/><child link="link%d"/>' ...
                          '<origin xyz="%s" rpy="%s"/><axis xyz="0 0 1"/>%s</joint>'], ...
                         i, kind, parent, i, num(xyz), num(urdf_rpy(xyz_rotation(LP.Qi(:, i)))), limit);
    L{end + 1} = link_text(sprintf('link%d', i), LP.m(i), -LP.cc(:, i, i), LP.inertia(:, 3 * i - 2:3 * i));
    if internal || LP.SE(i) == 1
      k = k + LP.SE(i);
      if internal
        name = sprintf('sd_end%d', i);
      elseif k <= numel(names)
        name = names{k};
      else
        name = sprintf('end%d', k);
      end
      L{end + 1} = sprintf(['  <joint name="%s_joint" type="fixed"><parent link="link%d"/><child link="%s"/>' ...
                            '<origin xyz="%s" rpy="%s"/></joint>'], name, i, name, ...
                           num(LP.ce(:, i) - LP.cc(:, i, i)), num(urdf_rpy(xyz_rotation(LP.Qe(:, i)))));
      L{end + 1} = sprintf('  <link name="%s"/>', name);
    end
  end
  L{end + 1} = '</robot>';
  text = [strjoin(L, "\n") "\n"];
  if ~isempty(file)
    fid = fopen(file, 'w');
    if fid < 0
      error('spacearm:error', 'lp2urdf: cannot write `%s`', file);
    end
    fputs(fid, text);
    fclose(fid);
  end
end

function s = link_text(name, mass, com, I)
  s = sprintf(['  <link name="%s"><inertial><origin xyz="%s" rpy="0 0 0"/><mass value="%s"/>' ...
               '<inertia ixx="%s" ixy="%s" ixz="%s" iyy="%s" iyz="%s" izz="%s"/></inertial></link>'], ...
              name, num(com), num(mass), num(I(1, 1)), num(I(1, 2)), num(I(1, 3)), num(I(2, 2)), ...
              num(I(2, 3)), num(I(3, 3)));
end

function s = num(v)
  % Full double precision (17 significant digits), space separated.
  s = strtrim(sprintf('%.17g ', v));
  s = strrep(s, '-0 ', '0 ');
end
