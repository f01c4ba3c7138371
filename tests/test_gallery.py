"""The gallery (cartilage.site.gallery) against the chapters, and ``python -m cartilage figures`` on a subset."""

import io
import struct

import pytest

from cartilage import __main__ as cli
from cartilage.site import gallery


def _png_size(data: bytes):
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def test_entries_are_the_chapters_figures_made_by_the_same_functions():
    book = gallery.chapter_figures()
    assert {e.label: (e.chapter, e.function) for e in gallery.ENTRIES} == book
    assert len(gallery.ENTRIES) == len({e.label for e in gallery.ENTRIES})  # each label once (no count to keep)


def test_gallery_page_is_up_to_date():
    assert gallery.page_text() == (gallery.BOOK / "gallery.md").read_text(), "run: python -m cartilage gallery"


def test_gallery_images_are_the_chapters_own(tmp_path):
    """The page refers to the images the build writes (no copy in the repository): one per entry, each the PNG its
    chapter stores."""
    paths = gallery.write_images(tmp_path)
    assert [p.name for p in paths] == [f"{e.label}.png" for e in gallery.ENTRIES]
    for e, path in zip(gallery.ENTRIES, paths, strict=True):
        assert path.read_bytes() == gallery.stored_png(e.label)
        assert f'src="{gallery.IMAGES}/{e.label}.png"' in gallery.page_text()


@pytest.mark.parametrize("label", [e.label for e in gallery.ENTRIES])
def test_every_figure_is_the_one_its_chapter_stores(label):
    """The gallery's code, run now, draws the figure the chapter stored when make notebooks last ran: the same size
    in pixels and the same pixels. Measured here: no pixel differs. A figure function whose drawing changes fails:
    one curve moved up by a pixel changes 0.1 to 0.6 % of the pixels (measured on fig-beta0, fig-approach and
    fig-errors-delta); the allowance, 0.05 % of the pixels off by more than a quarter of full scale, is for
    anti-aliasing that another machine's last bits may flip. And its smallest text is at least MIN_TEXT_PX (10 px)
    high in the chapter's column at 1280 px (COLUMN_PX, which the browser test measures)."""
    from matplotlib import image

    from cartilage.site import figures

    stored = image.imread(io.BytesIO(gallery.stored_png(label)))
    buffer = io.BytesIO()
    fig = gallery.make(label)
    assert figures.smallest_text_px(fig) >= figures.MIN_TEXT_PX, "text too small at reading size: narrow the figure"
    fig.savefig(buffer, format="png", dpi=100, bbox_inches="tight")  # the chapters' inline figures
    now = image.imread(io.BytesIO(buffer.getvalue()))
    assert now.shape == stored.shape, "the figure changed size: run make notebooks if that is intended"
    off = (abs(now[..., :3] - stored[..., :3]).max(axis=-1) > 0.25).mean()
    assert off < 5e-4, f"{off:.2%} of the pixels differ from the chapter's figure"


def test_command_makes_png_and_pdf_of_a_subset(tmp_path, capsys):
    labels = ["fig-beta0", "fig-approach", "fig-errors-delta"]
    assert cli.main(["figures", "--out", str(tmp_path), "--only", *labels]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split()[0] for line in lines[:3]] == ["[", "[", "["] or all("/3]" in line for line in lines[:3])
    for label in labels:
        stem = label.removeprefix("fig-")
        assert (tmp_path / f"{stem}.pdf").read_bytes()[:5] == b"%PDF-"
        width, height = _png_size((tmp_path / f"{stem}.png").read_bytes())
        # the same figure size as the chapter's stored image (a different function or size would change it)
        w0, h0 = _png_size(gallery.stored_png(label))
        assert width / height == pytest.approx(w0 / h0, rel=0.02)


def test_progress_names_each_figure(tmp_path):
    out = io.StringIO()
    gallery.make_all(tmp_path, ["fig-beta0"], formats=("png",), progress=lambda s: print(s, file=out))
    assert "[ 1/1] fig-beta0" in out.getvalue() and "beta0_curve" in out.getvalue()


@pytest.mark.parametrize("call, error, match", [
    (lambda p: gallery.make_all(p, ["fig-nope"]), KeyError, "label"),
    (lambda p: gallery.make_all(p, ["fig-beta0"], formats=("gif",)), ValueError, "formats"),
    (lambda p: gallery.make_all(p, ["fig-beta0"], formats=()), ValueError, "formats"),
])
def test_bad_input(tmp_path, call, error, match):
    with pytest.raises(error, match=match):
        call(tmp_path)
