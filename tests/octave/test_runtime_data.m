% params.data of dyn_coupled_hp25_runtime: omitted, it solves as the literal dyn_coupled_hp25;
% a tighter acceleration bound is applied; bad data gives invalid_input and its reason; an
% unknown field is an error. Run by CTest (octave.runtime_data) with the MEX folder on the path.
1;

hp = 25; ts = 0.01;
zref = zeros(hp + 1, 6);
zref(:, 1) = 10 * ts * (0:hp)';
zref(:, 4) = 12;
params.x0 = zref(1, :)'; params.x0(2) = 0.5; params.x0(4) = 10;
params.zref = zref;

[u_literal, info_literal] = dyn_coupled_hp25(params);
[u_runtime, info_runtime] = dyn_coupled_hp25_runtime(params);
assert(strcmp(info_runtime.status, 'optimal'));
assert(strcmp(info_runtime.invalid_input, 'none'));
assert(max(abs(u_runtime(:) - u_literal(:))) <= 1e-12);

params.data.R = [10; 0.01];  % a lighter acceleration weight: the car accelerates hard
u = dyn_coupled_hp25_runtime(params);
assert(abs(u(1, 2) - 1) < 1e-9);  % the default a.upper
bounds = repmat([-pi / 4, pi / 4, -5, 1], hp, 1);
bounds(:, 4) = 0.2;  % a.upper [m/s^2] at every step
params.data.input_bounds = bounds;
u = dyn_coupled_hp25_runtime(params);
assert(abs(u(1, 2) - 0.2) < 1e-9);

params.data.input_bounds(3, 1) = 1;  % delta.lower > delta.upper at step 3
[u, info] = dyn_coupled_hp25_runtime(params);
assert(strcmp(info.status, 'invalid_input'));
assert(strcmp(info.invalid_input, 'lower_above_upper'));

params.data = struct('R', [10; -1]);
[u, info] = dyn_coupled_hp25_runtime(params);
assert(strcmp(info.invalid_input, 'weight_not_semidefinite'));

params.data = struct('S', [1; 1]);
try
  dyn_coupled_hp25_runtime(params);
  error('an unknown field must be an error');
catch err
  assert(~isempty(strfind(err.message, 'params.data.S: not a run-time field')));
end
params = rmfield(params, 'data');
params.data = struct('Q', ones(6, 1));
try
  dyn_coupled_hp25(params);
  error('a literal solver must reject data');
catch err
  assert(~isempty(strfind(err.message, 'no run-time data')));
end
printf('octave.runtime_data: ok\n');
