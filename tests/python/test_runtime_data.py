"""Run-time data (Input::data) from Python: dyn_coupled_hp25_runtime against its literal twin
dyn_coupled_hp25 with the defaults, a changed weight and limit, and bad data. Run by CTest
(python.runtime_data) with PYTHONPATH holding the modules."""
import math
import unittest

import numpy as np

import dyn_coupled_hp25
import dyn_coupled_hp25_runtime as rt


def straight_road(offset):
    """A straight reference at 10 m/s along X, the car `offset` m beside it."""
    hp, ts = rt.horizon, rt.sampling_time
    zref = np.zeros((hp + 1, rt.num_states))
    zref[:, 0] = 10.0 * ts * np.arange(hp + 1)
    zref[:, 3] = 10.0
    x0 = zref[0].copy()
    x0[1] = offset
    return x0, zref


class RuntimeDataTest(unittest.TestCase):
    def test_defaults_are_the_description(self):
        data = rt.default_data()
        self.assertEqual(sorted(data), sorted(rt.runtime_fields))
        np.testing.assert_array_equal(data["Q"], [100, 100, 10, 1, 1, 1])
        self.assertEqual(data["input_bounds"].shape, (rt.control_horizon, 4))
        self.assertAlmostEqual(data["input_bounds"][3][1], math.radians(45))
        self.assertEqual(rt.runtime_fields["input_bounds"], "delta.lower delta.upper a.lower a.upper")
        self.assertEqual(dyn_coupled_hp25.default_data(), {})

    def test_defaults_give_the_literal_solver(self):
        x0, zref = straight_road(0.8)
        literal = dyn_coupled_hp25.Solver().solve(x0, zref)
        runtime = rt.Solver().solve(x0, zref)
        explicit = rt.Solver().solve(x0, zref, data=rt.default_data())
        self.assertEqual(literal.status_text, "optimal")
        np.testing.assert_allclose(runtime.u, literal.u, rtol=0, atol=1e-12)
        np.testing.assert_array_equal(explicit.u, runtime.u)
        self.assertEqual(runtime.invalid_input, "none")

    def test_a_tighter_acceleration_limit_is_applied(self):
        x0, zref = straight_road(0.0)
        zref[:, 3] = 12.0  # faster than the car: it accelerates
        bounds = rt.default_data()["input_bounds"]
        light = [10.0, 0.01]  # a lighter acceleration weight: the car accelerates hard
        free = rt.Solver().solve(x0, zref, data={"R": light})
        bounds[:, 3] = 0.2  # a.upper [m/s^2] at every step
        limited = rt.Solver().solve(x0, zref, data={"R": light, "input_bounds": bounds})
        self.assertAlmostEqual(free.u[0][1], 1.0, places=9)  # the default a.upper
        self.assertAlmostEqual(limited.u[0][1], 0.2, places=9)

    def test_bad_data_gives_the_reason(self):
        x0, zref = straight_road(0.5)
        solver = rt.Solver()
        tube = rt.default_data()["tube"]
        tube[4][1] = -0.1
        result = solver.solve(x0, zref, data={"tube": tube})
        self.assertEqual(result.status, rt.Status.invalid_input)
        self.assertEqual(result.invalid_input, "negative_limit")
        result = solver.solve(x0, zref, data={"R": [10.0, float("nan")]})
        self.assertEqual(result.invalid_input, "non_finite_data")
        result = solver.solve(x0, zref, data={"R": [10.0, 0.0]})
        self.assertEqual(result.invalid_input, "input_weight_not_definite")
        x0[0] = float("nan")
        self.assertEqual(solver.solve(x0, zref).invalid_input, "non_finite_state")
        with self.assertRaises(KeyError):
            solver.solve(x0, zref, data={"S": [1.0, 1.0]})
        with self.assertRaises(ValueError):
            solver.solve(x0, zref, data={"Q": [1.0, 2.0]})
        with self.assertRaises(TypeError):
            dyn_coupled_hp25.Solver().solve(x0, zref, data={"Q": [1.0] * 6})


if __name__ == "__main__":
    unittest.main()
