"""The Python modules of double_integrator and kin_lat_hp25 against the C++ solvers.

record_solves (C++) recorded closed-loop sequences of inputs and the C++ API's outputs; here the
same inputs go, in the same order, to one Solver per module. Run by CTest (python.modules) with
PYTHONPATH holding the modules and MPCGEN_RECORDING naming the recording.
"""
import json
import os
import threading
import unittest

import numpy as np

import double_integrator
import kin_lat_hp25

MODULES = {"double_integrator": double_integrator, "kin_lat_hp25": kin_lat_hp25}

with open(os.environ["MPCGEN_RECORDING"], encoding="utf-8") as f:
    RECORDING = json.load(f)


def inputs(step):
    return {key: np.array(value) for key, value in step["input"].items()}


def mismatches(result, expected):
    """The fields where a Result differs from a recorded output (exact comparison: same code)."""
    found = []
    if int(result.status) != expected["status"]:
        found.append("status")
    for key in ("iterations", "active_constraints", "objective", "primal_residual", "dual_residual"):
        if getattr(result, key) != expected[key]:
            found.append(key)
    for key in ("u", "z", "slack"):
        if not np.array_equal(getattr(result, key), np.array(expected[key])):
            found.append(key)
    return found


def replay(module, steps):
    solver = module.Solver()
    return [mismatches(solver.solve(**inputs(step)), step["output"]) for step in steps]


class SolverModuleTest(unittest.TestCase):
    def test_one_solver_reproduces_the_cpp_sequence(self):
        for name, module in MODULES.items():
            with self.subTest(solver=name):
                steps = RECORDING[name]
                self.assertGreaterEqual(len(steps), 40)
                for index, found in enumerate(replay(module, steps)):
                    self.assertEqual(found, [], f"{name} step {index}")

    def test_the_recording_depends_on_the_kept_workspace(self):
        # A fresh Solver per step (no warm start) must differ from the recording somewhere,
        # otherwise the test above could not tell whether the workspace is kept.
        for name, module in MODULES.items():
            with self.subTest(solver=name):
                differing = 0
                for step in RECORDING[name]:
                    result = module.Solver().solve(**inputs(step))
                    differing += result.iterations != step["output"]["iterations"]
                self.assertGreater(differing, 0)

    def test_module_describes_its_solver(self):
        self.assertEqual(double_integrator.name, "double_integrator")
        self.assertEqual(double_integrator.state_names, ["x", "y", "vx", "vy"])
        self.assertEqual(double_integrator.input_names, ["ax", "ay"])
        self.assertTrue(double_integrator.linear_model)
        self.assertEqual(double_integrator.horizon, 15)
        self.assertAlmostEqual(double_integrator.sampling_time, 0.1)
        self.assertEqual(kin_lat_hp25.parameter_names, ["a"])
        self.assertFalse(kin_lat_hp25.linear_model)
        self.assertEqual(kin_lat_hp25.dtype, np.dtype("float64"))

    def test_outputs_are_numpy_arrays_of_the_solver_shapes(self):
        step = RECORDING["kin_lat_hp25"][0]
        result = kin_lat_hp25.Solver().solve(**inputs(step))
        self.assertEqual(result.status, kin_lat_hp25.Status.optimal)
        self.assertEqual(result.status_text, "optimal")
        self.assertEqual(result.u.shape, (25, 1))
        self.assertEqual(result.z.shape, (26, 4))
        self.assertEqual(result.u.dtype, np.float64)

    def test_settings_reach_the_solver(self):
        step = RECORDING["double_integrator"][0]
        self.assertGreater(step["output"]["iterations"], 1)
        solver = double_integrator.Solver()
        self.assertEqual(solver.settings.max_iterations, 1000)  # the description's solver.max_iterations
        solver.settings.max_iterations = 1
        result = solver.solve(**inputs(step))
        self.assertEqual(result.status, double_integrator.Status.max_iterations)
        self.assertEqual(result.iterations, 1)
        self.assertFalse(solver.settings.shift_warm_start)  # the description's warm_start: true
        solver.settings.shift_warm_start = True
        self.assertTrue(solver.settings.shift_warm_start)

    def test_reset_forgets_the_warm_start(self):
        steps = RECORDING["double_integrator"]
        solver = double_integrator.Solver()
        for step in steps[:5]:
            solver.solve(**inputs(step))
        solver.reset()
        cold = double_integrator.Solver().solve(**inputs(steps[5]))
        after_reset = solver.solve(**inputs(steps[5]))
        self.assertEqual(after_reset.iterations, cold.iterations)
        np.testing.assert_array_equal(after_reset.u, cold.u)

    def test_wrong_fields_are_errors_naming_the_field(self):
        step = inputs(RECORDING["kin_lat_hp25"][0])
        solver = kin_lat_hp25.Solver()
        with self.assertRaisesRegex(ValueError, r"x0: expected shape \(4,\), got \(3,\)"):
            solver.solve(**{**step, "x0": np.zeros(3)})
        with self.assertRaisesRegex(TypeError, "param: required"):
            solver.solve(**{k: v for k, v in step.items() if k != "param"})
        with self.assertRaisesRegex(TypeError, "only a linear model"):
            solver.solve(**step, A=np.zeros((25, 4, 4)))
        linear = inputs(RECORDING["double_integrator"][0])
        with self.assertRaisesRegex(TypeError, "A and B: required"):
            double_integrator.Solver().solve(**{k: v for k, v in linear.items() if k != "A"})

    def test_nan_input_is_a_status_not_an_exception(self):
        step = inputs(RECORDING["kin_lat_hp25"][0])
        step["x0"][1] = np.nan
        result = kin_lat_hp25.Solver().solve(**step)
        self.assertEqual(result.status, kin_lat_hp25.Status.invalid_input)

    def test_lists_convert_like_arrays(self):
        step = RECORDING["kin_lat_hp25"][0]
        result = kin_lat_hp25.Solver().solve(**step["input"])  # nested Python lists
        self.assertEqual(mismatches(result, step["output"]), [])

    def test_solvers_in_threads_reproduce_the_sequence(self):
        # The GIL is released while solving; two solvers per module in parallel threads must not
        # interfere with each other.
        outcomes = {}

        def run(key):
            outcomes[key] = replay(MODULES[key[0]], RECORDING[key[0]])

        keys = [(name, copy) for name in MODULES for copy in range(2)]
        threads = [threading.Thread(target=run, args=(key,)) for key in keys]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
        self.assertEqual(sorted(outcomes), sorted(keys))
        for key, found in outcomes.items():
            self.assertEqual([f for f in found if f], [], key)


if __name__ == "__main__":
    unittest.main()
