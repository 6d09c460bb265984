% The MEX files of double_integrator and kin_lat_hp25 against the C++ solvers: the closed-loop
% sequences recorded by tests/python/record_solves, replayed through [u, info] = name(params),
% must give identical outputs; then errors and settings. Run by CTest (octave.mex) with the MEX
% folder on the path and MPCGEN_RECORDING naming the recording.
1;

function params = params_of(step)
  params = step.input;
  if isfield(params, 'A')  % recorded as A[stage][row][col]; the MEX takes A(:, :, stage)
    params.A = permute(params.A, [2 3 1]);
    params.B = permute(params.B, [2 3 1]);
  end
end

% Octave's jsondecode does not round every decimal to the nearest double (an input may be one
% unit in the last place off), so values are compared to 1e-10 relative; counts and status exactly.
function same = close(a, b)
  same = isequal(size(a), size(b)) && all(abs(a(:) - b(:)) <= 1e-10 * max(1, abs(b(:))));
end

function found = mismatches(u, info, out)
  found = {};
  if ~close(u, reshape(out.u, size(u))), found{end + 1} = 'u'; end
  if ~close(info.z, reshape(out.z, size(info.z))), found{end + 1} = 'z'; end
  if ~close(info.slack, out.slack(:)), found{end + 1} = 'slack'; end
  if ~close(info.objective, out.objective), found{end + 1} = 'objective'; end
  if abs(info.primal_residual - out.primal_residual) > 1e-10, found{end + 1} = 'primal_residual'; end
  if abs(info.dual_residual - out.dual_residual) > 1e-10, found{end + 1} = 'dual_residual'; end
  names = {'iterations', 'active_constraints'};
  for n = 1:numel(names)
    if info.(names{n}) ~= out.(names{n}), found{end + 1} = names{n}; end
  end
  if info.status_code ~= out.status, found{end + 1} = 'status'; end
end

function replay_matches(name, steps)
  clear('-f', name);  % a fresh workspace
  for k = 1:numel(steps)
    [u, info] = feval(name, params_of(steps(k)));
    found = mismatches(u, info, steps(k).output);
    assert(isempty(found), sprintf('%s step %d differs in: %s', name, k, strjoin(found, ', ')));
  end
  printf('%s: %d recorded solves reproduced\n', name, numel(steps));
end

function warm_start_matters(name, steps)
  % Cleared before every call (no warm start) the iterations must differ somewhere; otherwise
  % replay_matches could not tell whether the workspace is kept.
  differing = 0;
  for k = 1:numel(steps)
    clear('-f', name);
    [~, info] = feval(name, params_of(steps(k)));
    differing += info.iterations ~= steps(k).output.iterations;
  end
  assert(differing > 0, sprintf('%s: the recording does not depend on the warm start', name));
end

function expect_error(id, f)
  try
    f();
  catch err
    assert(strcmp(err.identifier, id), sprintf('expected %s, got %s: %s', id, err.identifier, err.message));
    return;
  end
  error('test:noError', 'expected the error %s', id);
end

recording = jsondecode(fileread(getenv('MPCGEN_RECORDING')));
replay_matches('double_integrator', recording.double_integrator);
replay_matches('kin_lat_hp25', recording.kin_lat_hp25);
warm_start_matters('double_integrator', recording.double_integrator);
warm_start_matters('kin_lat_hp25', recording.kin_lat_hp25);

params = params_of(recording.double_integrator(1));
clear -f double_integrator
[u, info] = double_integrator(params, struct('max_iterations', 1));
assert(strcmp(info.status, 'max_iterations') && info.iterations == 1, 'settings.max_iterations is not applied');
assert(isequal(size(u), [15 2]) && isequal(size(info.z), [16 4]));

lateral = params_of(recording.kin_lat_hp25(1));
lateral.x0(2) = NaN;
[~, info] = kin_lat_hp25(lateral);
assert(strcmp(info.status, 'invalid_input'), 'NaN input must be the status invalid_input');
lateral = params_of(recording.kin_lat_hp25(1));
lateral.x0 = lateral.x0';  % a row vector is a vector too
[~, info] = kin_lat_hp25(lateral);
assert(strcmp(info.status, 'optimal'));

expect_error('mpcgen:missingField', @() kin_lat_hp25(rmfield(lateral, 'x0')));
expect_error('mpcgen:missingField', @() kin_lat_hp25(rmfield(lateral, 'param')));
expect_error('mpcgen:shape', @() kin_lat_hp25(setfield(lateral, 'zref', zeros(3, 4))));
expect_error('mpcgen:missingField', @() double_integrator(rmfield(params, 'A')));
expect_error('mpcgen:usage', @() kin_lat_hp25(42));
printf('octave MEX tests passed\n');
