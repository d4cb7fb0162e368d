import matplotlib
import matplotlib.pyplot as plt
import pytest

matplotlib.use("Agg")


@pytest.fixture(autouse=True)
def _close_figures():
    """Close the figures a test drew (plots return their Axes and leave them open)."""
    yield
    plt.close("all")


@pytest.fixture(autouse=True)
def _progress_back_on():
    """``stabkit --quiet`` (main(["--quiet", ...]) in a test) switches the progress bars off
    for the whole process; switch them back on after each test."""
    yield
    from stabkit.progress import show_progress

    show_progress(True)
