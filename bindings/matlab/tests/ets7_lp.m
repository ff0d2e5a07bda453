function LP = ets7_lp()
  % ETS-VII in SpaceDyn's LP form, written from the reference sheet
  % /work/shared/reference/ets7.md (Yoshida, IJRR 22(5), 2003, Table 1 and
  % Fig. 5; the full inertia tensors of the sheet): t (parent centroid ->
  % joint, parent frame), f (joint -> own centroid, own frame), X-Y-Z angles
  % Qi, the hand on link 6 at (0, 0.266, 0) from its centroid.
  n = 6;
  LP.num_q = n;
  LP.BB = [0 1 2 3 4 5];
  LP.SS = -eye(n) + diag(ones(1, n - 1), 1);
  LP.S0 = [1 0 0 0 0 0];
  LP.SE = [0 0 0 0 0 1];
  LP.J_type = 'RRRRRR';
  t = [-0.785 -0.295 1.0; 0 0.275 0.175; 0.435 0 0; 0.315 0 0; 0 0 -0.1335; 0 0 0.1385]';
  f = [0 0 0.175; 0.435 0 0; 0.315 0 0.275; 0 0 -0.1335; 0 0 0.1385; 0 0 0.266]';
  LP.Qi = [0 0 0; -pi/2 0 -pi/2; 0 0 pi/2; 0 0 -pi/2; pi/2 pi/2 0; pi pi/2 0]';
  LP.c0 = zeros(3, n); LP.c0(:, 1) = t(:, 1);
  LP.cc = zeros(3, n, n);
  for i = 1:n
    LP.cc(:, i, i) = -f(:, i);
    if i > 1
      LP.cc(:, i - 1, i) = t(:, i);
    end
  end
  LP.ce = zeros(3, n); LP.ce(:, 6) = [0; 0.266; 0];
  LP.Qe = zeros(3, n);
  LP.m0 = 2552;
  LP.m = [35.01 22.45 21.89 16.54 26.0 18.49];
  LP.mass = LP.m0 + sum(LP.m);
  LP.inertia0 = [6206 48.16 78.52; 48.16 3541 -29.22; 78.52 -29.22 7087];
  LP.inertia = [[1.218 -0.07309 0.00071; -0.07309 0.5132 0.1132; 0.00071 0.1132 1.692] ...
                [0.102 0 -0.00214; 0 3.378 0; -0.00214 0 3.752] ...
                [0.4327 0 -0.6328; 0 2.266 0; -0.6328 0 2.528] ...
                [0.3878 0 0.01675; 0 0.3963 0; 0.01675 0 0.07271] ...
                [0.5727 0 -0.2313; 0 0.5987 0; -0.2313 0 0.1290] ...
                [0.165 0.000781 -0.0145; 0.000781 0.241 -0.000137; -0.0145 -0.000137 0.2590]];
end
