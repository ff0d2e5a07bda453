function joints = j_num(LP, num_e)
  % j_num  The links from the base out to end point num_e (the num_e-th
  % link with LP.SE = 1), as a row.
  ie = find(LP.SE == 1);
  if ~isscalar(num_e) || num_e ~= fix(num_e) || num_e < 1 || num_e > numel(ie)
    error('spacearm:error', 'num_e = %s: the LP has %d end points (LP.SE)', num2str(num_e), numel(ie));
  end
  joints = ie(num_e);
  while LP.BB(joints(1)) ~= 0
    joints = [LP.BB(joints(1)) joints];
  end
end
