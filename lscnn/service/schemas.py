"""Response models (they document the JSON bodies in openapi.yaml)."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, Field

from lscnn.matching import PART_SLOPE


class ErrorBody(BaseModel):
    error: str = Field(description="machine-readable code, e.g. too_many_vertices")
    detail: str = Field(description="what was expected and what was found")


class DescriptorsOut(BaseModel):
    model: str
    shape_id: str
    n_vertices: int
    computed_on: int = Field(
        description="vertices of the shape the spectrum was computed on: n_vertices, or "
        "a simplified proxy's for shapes above LSCNN_PROXY_ABOVE vertices"
    )
    working_copy: list[str] = Field(
        default_factory=list,
        description="what the working copy the spectrum was computed on did to the shape "
        "(welded, triangulated, bridged, largest_component, winding_repaired, holes_filled); "
        "empty: the shape as sent. The descriptors are always one row per vertex sent",
    )
    dim: int
    descriptors: list[list[float]] = Field(description="[N, Q] float32 values")


class SimilarityOut(BaseModel):
    model: str
    shape_id: str
    n_vertices: int
    vertex: list[int]
    distance: list[list[float]] = Field(
        description="distance[j][i]: descriptor distance from vertex[j] to vertex i"
    )


class CorrespondOut(BaseModel):
    model: str = Field(description="the model used (what auto resolved to)")
    method: str
    init: str = Field(
        description="nn: descriptors; fmap: the initialisation whose refined map won "
        "(model+wks, model+wks@20, wks, model, wks@20 or model@20: descriptors and WKS bands "
        "fitted on 30 or 20 eigenpairs, the WKS bands alone, or the descriptors alone; @20: "
        "on 20 eigenpairs)"
    )
    repaired: float = Field(
        default=0.0,
        description="fmap: share of the source's area matched again by the landmark repair, "
        "which runs where no initialisation's map was accepted (0: it did not run or changed "
        "nothing; always 0 for nn)",
    )
    slope: float = Field(
        default=1.0,
        description="fmap: the spectral slope of the map's functional map, 1 between "
        f"complete shapes; below {PART_SLOPE} the source was matched as a part of the target (a "
        "partial scan) by a rectangular ZoomOut of that slope, which is about the share of "
        "the target's area the source covers (biased towards 1); above its inverse, with "
        "reversed, the target was matched as a part of the source; 1 for nn",
    )
    reversed: bool = Field(
        default=False,
        description="fmap: the target was matched as a part of the source (a partial scan "
        "sent as the target): the map was found from the target to the source, as a part's, "
        "and inverted, each source vertex taking the target vertex whose image lies nearest "
        "to it; init and repaired (then a share of the target's area) are that match's",
    )
    share: float = Field(
        default=1.0,
        description="fmap: below 1, the source was matched a second time as a part covering "
        "this share of the target's area (read from the first map), its WKS bands at the "
        "target's scale, and that map was returned; 1 otherwise and for nn",
    )
    cropped: float = Field(
        default=1.0,
        description="fmap: below 1, the source was a part of the target and the map was "
        "matched again onto the region of the target the map before it landed on, cut out "
        "as a shape of its own covering this share of the target's area (init and repaired "
        "are that match's); 1 otherwise and for nn",
    )
    source_id: str
    target_id: str
    n_source: int
    n_target: int
    source_computed_on: int = Field(description="see DescriptorsOut.computed_on")
    target_computed_on: int = Field(description="see DescriptorsOut.computed_on")
    source_working_copy: list[str] = Field(
        description="see DescriptorsOut.working_copy. fmap with a point cloud: the pair is "
        "matched with the clouds triangulated and again as bare points (their own point-cloud "
        "Laplacian, with the cloud model auto stands for, where the model serves clouds), and "
        "the map of lower functional-map energy in the bare points' eigenbases is returned "
        "(a map that keeps left and right before a mirror image); a cloud without triangulated "
        "here was matched as bare points"
    )
    target_working_copy: list[str] = Field(description="see source_working_copy")
    map: list[int] = Field(description="map[i]: target vertex matched to source vertex i")
    distance: list[float] = Field(description="descriptor distance of each matched pair")


class ShapeOut(BaseModel):
    shape_id: str
    n_vertices: int
    n_faces: int
    is_point_cloud: bool


class ModelOut(BaseModel):
    name: str
    kind: str
    dim: int
    k: int
    point_clouds: bool = Field(description="serves point clouds (no orientation channels)")
    auto_for: list[str] = Field(
        default_factory=list,
        description="where model=auto picks it: task/input pairs such as fmap/mesh, nn/cloud",
    )
    default: bool
    metadata: dict[str, Any]


class ModelsOut(BaseModel):
    default: str
    models: list[ModelOut]


class Health(BaseModel):
    status: str
    models: list[str] = []
