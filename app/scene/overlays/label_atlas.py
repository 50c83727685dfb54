"""Many short texts drawn as one 2-D actor (the knot labels' drag frames).

VTK's label mappers (pyvista's point labels, ``vtkLabeledDataMapper``) rasterise and place every
text again in each frame, whether the texts changed or not: on software OpenGL a hundred knot
labels were a large part of every drag frame. Here the texts are rendered once, by VTK's own text
renderer (the same fonts), each on its box, into one texture atlas; a frame then draws one mesh of
rectangles in display pixels (``vtkPolyDataMapper2D`` with a ``vtkTexturedActor2D``, as VTK's logo
representation draws its image), and moving the labels moves only the rectangles' corners. Drawn in
the overlay pass, the labels are in front of the whole scene.

Corners are whole pixels and the texture is sampled without interpolation, so every text is
drawn texel for pixel, as sharp as VTK's own label mappers draw it.
"""
from __future__ import annotations

import numpy as np
import pyvista as pv
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingCore import (
    vtkPolyDataMapper2D,
    vtkTextProperty,
    vtkTextRenderer,
    vtkTexture,
    vtkTexturedActor2D,
)

#: rows of transparent pixels between two boxes of the atlas
GAP = 1


def text_image(prop: vtkTextProperty, text: str, dpi: int) -> np.ndarray:
    """The text rendered by VTK as an RGBA array (rows from the bottom, as VTK's images), cut
    to the text's extent; (0, 0, 4) for an empty text."""
    if not text:
        return np.zeros((0, 0, 4), np.uint8)
    image, dims = vtkImageData(), [0, 0]
    if not vtkTextRenderer.GetInstance().RenderString(prop, text, image, dims, dpi):
        return np.zeros((0, 0, 4), np.uint8)
    nx, ny, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(ny, nx, -1)
    return np.ascontiguousarray(pixels[:dims[1], :dims[0]])


def boxed(text: np.ndarray, margin: int, opacity: float) -> np.ndarray:
    """The text over a white box ``margin`` pixels wider on each side, of ``opacity``, its
    corner pixels rounded off; straight (not premultiplied) RGBA."""
    h, w = text.shape[0] + 2 * margin, text.shape[1] + 2 * margin
    box = np.zeros((h, w, 4))
    box[..., :3] = 1.0
    box[..., 3] = opacity
    box[[0, 0, -1, -1], [0, -1, 0, -1], 3] = opacity / 2          # rounded corners
    if text.size:
        ink = text[..., 3:] / 255.0
        inner = box[margin: margin + text.shape[0], margin: margin + text.shape[1]]
        inner[..., :3] = text[..., :3] / 255.0 * ink + inner[..., :3] * (1 - ink)
        inner[..., 3:] = ink + inner[..., 3:] * (1 - ink)
    return np.round(box * 255).astype(np.uint8)


class LabelAtlas:
    """Texts on boxes, drawn by one 2-D ``actor`` at the corners given to :meth:`place`."""

    def __init__(self, color: str, font_size: int, margin: int, opacity: float, bold: bool = True) -> None:
        self.margin, self.opacity, self.color = margin, opacity, color
        self.prop = vtkTextProperty()
        self.prop.SetFontSize(font_size)
        self.prop.SetFontFamilyToArial()
        self.prop.SetBold(bold)                       # bold: as pyvista draws point labels
        self.texts: list[str] = []
        self.sizes = np.zeros((0, 2))                 # each box's pixel width and height
        self.mesh = pv.PolyData()
        self.texture = vtkTexture()
        self.texture.InterpolateOff()
        self.texture.SetColorModeToDirectScalars()
        mapper = vtkPolyDataMapper2D()
        mapper.SetInputData(self.mesh)
        mapper.ScalarVisibilityOff()
        self.actor = vtkTexturedActor2D()
        self.actor.SetMapper(mapper)
        self.actor.SetTexture(self.texture)
        self.actor.SetPickable(False)

    def set_texts(self, texts: list[str], dpi: int, colors: list[str] | None = None) -> np.ndarray:
        """Paint the texts into the atlas (one box each, in a column), in the atlas's colour or
        each in its own of ``colors``; their boxes' sizes."""
        boxes = []
        for i, text in enumerate(texts):
            self.prop.SetColor(pv.Color(colors[i] if colors else self.color).float_rgb)
            boxes.append(boxed(text_image(self.prop, text, dpi), self.margin, self.opacity))
        self.texts = list(texts)
        self.sizes = np.array([b.shape[1::-1] for b in boxes], float).reshape(-1, 2)
        width = max([b.shape[1] for b in boxes] + [1])
        rows = np.concatenate([[0], np.cumsum([b.shape[0] + GAP for b in boxes])]).astype(int)
        atlas = np.zeros((max(1, rows[-1]), width, 4), np.uint8)
        for box, y in zip(boxes, rows):
            atlas[y: y + box.shape[0], : box.shape[1]] = box
        image = vtkImageData()
        image.SetDimensions(width, atlas.shape[0], 1)
        image.GetPointData().SetScalars(numpy_to_vtk(atlas.reshape(-1, 4), deep=True))
        self.texture.SetInputData(image)
        self.texture.Modified()
        n = len(boxes)
        x0, x1 = np.zeros(n), self.sizes[:, 0] / width
        y0, y1 = rows[:-1] / atlas.shape[0], (rows[:-1] + self.sizes[:, 1]) / atlas.shape[0]
        tcoords = np.stack([np.column_stack(c) for c in ((x0, y0), (x1, y0), (x1, y1), (x0, y1))], axis=1)
        quads = np.column_stack([np.full(n, 4), np.arange(4 * n).reshape(n, 4)]).ravel()
        mesh = pv.PolyData(np.zeros((4 * n, 3)), faces=quads) if n else pv.PolyData()
        if n:
            mesh.active_texture_coordinates = tcoords.reshape(-1, 2)
        self.mesh.copy_from(mesh)
        return self.sizes

    def place(self, corners: np.ndarray, shown: np.ndarray | None = None) -> None:
        """Each box's lower left corner at ``corners`` (n, 2) display pixels, rounded to whole
        pixels; a label not ``shown`` (its point out of the view's depth) is not drawn."""
        n = len(self.sizes)
        if n == 0 or len(corners) != n:
            return
        lower = np.round(np.asarray(corners, float))
        upper = lower + self.sizes
        xy = np.stack([lower, np.column_stack([upper[:, 0], lower[:, 1]]), upper,
                       np.column_stack([lower[:, 0], upper[:, 1]])], axis=1)
        if shown is not None:
            xy[~np.asarray(shown, bool)] = -1e4                      # a quad of no area, off the view
        points = np.zeros((4 * n, 3))
        points[:, :2] = xy.reshape(-1, 2)
        self.mesh.points = points
