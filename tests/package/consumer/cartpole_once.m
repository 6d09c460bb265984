% The consumer's MEX file through the installed package: one solve with the pole 0.2 rad off
% upright must be optimal and push the cart under the pole (F > 0).
params.x0 = [0; 0.2; 0; 0];
params.zref = zeros(41, 4);
[u, info] = cartpole(params);
assert(strcmp(info.status, 'optimal'), info.status);
assert(isequal(size(u), [40 1]) && u(1) > 0, 'the first force must push towards the lean');
printf('cartpole MEX: %s in %d iterations, F = %+.3f N\n', info.status, info.iterations, u(1));
