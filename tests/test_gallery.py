"""The gallery (cartilage.site.gallery) against the chapters, and ``python -m cartilage figures`` on a subset."""

import io

import pytest

from cartilage import __main__ as cli
from cartilage.site import figures, gallery


def test_entries_are_the_chapters_figures_made_by_the_same_functions():
    book = gallery.chapter_figures()
    assert {e.label: (e.chapter, e.function) for e in gallery.ENTRIES} == book
    assert len(gallery.ENTRIES) == len({e.label for e in gallery.ENTRIES})  # each label once (no count to keep)


def test_gallery_page_is_up_to_date():
    assert gallery.page_text() == (gallery.BOOK / "gallery.md").read_text(), "run: python -m cartilage gallery"


def test_gallery_images_are_the_chapters_own(tmp_path):
    """The page refers to the images the build writes (no copy in the repository): one per entry, each the PNG its
    chapter stores, and its narrow variant for a phone where the chapter stores one."""
    paths = {p.name: p for p in gallery.write_images(tmp_path)}
    expected = [f"{e.label}.png" for e in gallery.ENTRIES]
    expected += [f"{e.label}-narrow.png" for e in gallery.ENTRIES if gallery.stored_narrow_png(e.label) is not None]
    assert sorted(paths) == sorted(expected)
    for e in gallery.ENTRIES:
        assert paths[f"{e.label}.png"].read_bytes() == gallery.stored_png(e.label)
        assert f'src="{gallery.IMAGES}/{e.label}.png"' in gallery.page_text()
        narrow = gallery.stored_narrow_png(e.label)
        if narrow is not None:
            assert paths[f"{e.label}-narrow.png"].read_bytes() == narrow
            assert f'srcset="{gallery.IMAGES}/{e.label}-narrow.png"' in gallery.page_text()


def _same_pixels(fig, stored: bytes) -> None:
    from matplotlib import image

    now = image.imread(io.BytesIO(figures.png(fig)))  # the chapters' inline figures: 100 dpi, cropped
    before = image.imread(io.BytesIO(stored))
    assert now.shape == before.shape, "the figure changed size: run make notebooks if that is intended"
    off = (abs(now[..., :3] - before[..., :3]).max(axis=-1) > 0.25).mean()
    assert off < 5e-4, f"{off:.2%} of the pixels differ from the chapter's figure"


@pytest.mark.parametrize("label", [e.label for e in gallery.ENTRIES])
def test_every_figure_is_the_one_its_chapter_stores(label):
    """The gallery's code, run now, draws the figure the chapter stored when make notebooks last ran, and its narrow
    variant (the panels stacked, for a phone) where it has one: the same size in pixels and the same pixels. Measured
    here: no pixel differs. A figure function whose drawing changes fails: one curve moved up by a pixel changes 0.1
    to 0.6 % of the pixels (measured on fig-beta0, fig-approach and fig-errors-delta); the allowance, 0.05 % of the
    pixels off by more than a quarter of full scale, is for anti-aliasing that another machine's last bits may
    flip."""
    fig = gallery.make(label)
    _same_pixels(fig, gallery.stored_png(label))
    stored = gallery.stored_narrow_png(label)
    assert (stored is None) == (fig.narrow_variant is None), "the narrow variant changed: run make notebooks"
    if stored is not None:
        _same_pixels(fig.narrow_variant(), stored)


@pytest.mark.parametrize("label", [e.label for e in gallery.ENTRIES])
def test_every_figure_is_readable_in_the_column_and_on_a_phone(label):
    """Its smallest text is at least MIN_TEXT_PX (10 px) high in the chapter's column at 1280 px (COLUMN_PX, which
    the browser test measures), and at least MIN_PHONE_TEXT_PX (8 px) in a phone's column (PHONE_COLUMN_PX, at a
    412 px window), where the book shows the narrow variant if the figure has one."""

    fig = gallery.make(label)
    assert figures.smallest_text_px(fig) >= figures.MIN_TEXT_PX, "text too small at reading size: narrow the figure"
    phone = fig.narrow_variant() if fig.narrow_variant is not None else fig
    px = figures.smallest_text_px(phone, figures.PHONE_COLUMN_PX)
    assert px >= figures.MIN_PHONE_TEXT_PX, f"{px:.1f} px on a phone: give the figure a narrow variant or larger text"


def test_smallest_text_scales_with_the_image_as_stored():
    """smallest_text_px against a hand count: a 10-inch figure whose only text is 12 pt (12 * 100 / 72 = 16.67 px
    at 100 dpi), shown in a 500-px column, is scaled by 500 / (its cropped PNG's width in pixels)."""
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D


    fig = Figure(figsize=(10.0, 2.0))
    fig.add_artist(Line2D([0.0, 1.0], [0.5, 0.5]))  # across the whole figure: the crop keeps its width
    fig.text(0.5, 0.2, "label", fontsize=12)
    width = figures.png_size(figures.png(fig))[0]
    assert width == pytest.approx(1000 + 2 * 10, abs=3)  # 10 inches at 100 dpi and the 0.1-inch pad each side
    assert figures.smallest_text_px(fig, 500) == pytest.approx(12 * 100 / 72 * 500 / width, rel=1e-12)
    assert figures.smallest_text_px(fig, 5000) == pytest.approx(12 * 100 / 72, rel=1e-12)  # never scaled up


def test_a_figure_shows_its_narrow_variant_below_the_switch():
    """The HTML of a figure with a narrow variant: a <picture> whose <source> is the narrow PNG for windows narrower
    than NARROW_BELOW_PX, whose <img> is the figure itself, each with its text height in its own pixels."""
    import base64
    import re


    fig = gallery.make("fig-approach")
    page = fig._repr_html_()
    source = re.search(r'<source media="\(max-width: ([\d.]+)px\)" srcset="data:image/png;base64,([^"]+)">', page)
    assert float(source.group(1)) < figures.NARROW_BELOW_PX
    narrow = base64.b64decode(source.group(2))
    assert figures.png_size(narrow)[0] < figures.png_size(figures.png(fig))[0]
    assert narrow == figures.png(fig.narrow_variant())
    assert float(re.search(r'data-text-px="([\d.]+)"', page).group(1)) == pytest.approx(11 * 100 / 72, abs=0.01)
    assert 'data-text-px-narrow="' in page
    single = gallery.make("fig-beta0")._repr_html_()
    assert "<source" not in single and "data-text-px-narrow" not in single


def test_command_makes_png_and_pdf_of_a_subset(tmp_path, capsys):
    labels = ["fig-beta0", "fig-approach", "fig-errors-delta"]
    assert cli.main(["figures", "--out", str(tmp_path), "--only", *labels]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split()[0] for line in lines[:3]] == ["[", "[", "["] or all("/3]" in line for line in lines[:3])
    for label in labels:
        stem = label.removeprefix("fig-")
        assert (tmp_path / f"{stem}.pdf").read_bytes()[:5] == b"%PDF-"
        width, height = figures.png_size((tmp_path / f"{stem}.png").read_bytes())
        # the same figure size as the chapter's stored image (a different function or size would change it)
        w0, h0 = figures.png_size(gallery.stored_png(label))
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
