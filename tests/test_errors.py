"""The user-facing error types."""

from uavugv import InfeasibleError, InputError


def test_infeasible_is_an_input_error():
    """An infeasible scenario is a kind of bad input: the command line
    reports both in one line, and both are ValueErrors."""
    assert issubclass(InfeasibleError, InputError)
    assert issubclass(InputError, ValueError)
    err = InfeasibleError("point 3 is out of reach")
    assert str(err) == "point 3 is out of reach"
