"""The figure functions draw labelled axes and leave the user's matplotlib backend alone."""

import pytest

matplotlib = pytest.importorskip("matplotlib")


def test_no_backend_is_forced_and_axes_have_units():
    import matplotlib.pyplot as plt

    from derivation.interfaces.figures import figure_inverse

    before = matplotlib.get_backend()
    fig = figure_inverse(u=0.5)
    try:
        assert matplotlib.get_backend() == before
        ax = fig.axes[0]
        assert "Theta" in ax.get_xlabel() and "compression" in ax.get_ylabel()
        assert len(ax.lines) >= 3
    finally:
        plt.close(fig)


def test_save_all_refuses_nothing_silently(tmp_path, monkeypatch):
    # save_all writes one PNG per figure function into the folder (figures stubbed to stay fast)
    import matplotlib.pyplot as plt

    from derivation.interfaces import figures

    def tiny():
        fig, ax = plt.subplots()
        ax.plot([0, 1], [0, 1])
        return fig

    monkeypatch.setattr(figures, "FIGURES", tuple((name, tiny) for name, _ in figures.FIGURES))
    paths = figures.save_all(tmp_path / "out")
    assert [p.name for p in paths] == ["fig1_trajectory.png", "fig2_inverse_collision.png", "fig3_restitution.png",
                                       "fig4_cooling.png", "fig5_delayed_recovery.png", "fig6_criteria.png",
                                       "fig7_pade_anchors.png", "fig8_contact_models.png",
                                       "fig9_code_conversions.png", "fig10_dem_measured.png",
                                       "fig11_integrator_error.png", "fig12_strong_damping.png"]
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in paths)
