"""Typed stubs of shlight's native module (checked against the module by mypy's stubtest in
python/tests/test_stubs.py). Docstrings live in the module itself: help(shlight.NAME).

Conventions (docs/conventions.md): right-handed frame, +y up; real orthonormal SH without the
Condon-Shortley phase, index i = l(l+1)+m; coefficients float64 ((lmax+1)**2, channels) or
((lmax+1)**2,); a rotation R turns the environment (a light at d moves to R d).
"""
import os
from typing import Any, Callable, Dict, List, Literal, Mapping, Optional, Sequence, Tuple, Union, final, overload

import numpy as np
import numpy.typing as npt

_Path = Union[str, "os.PathLike[str]"]
_F32 = npt.NDArray[np.float32]
_F64 = npt.NDArray[np.float64]
_U32 = npt.NDArray[np.uint32]
_Floats = Union[npt.NDArray[np.float32], npt.NDArray[np.float64]]
# Small inputs read through numpy.asarray: arrays, lists, tuples, numbers.
_ArrayLike = npt.ArrayLike
# A progress callback: progress(stage, done, total).
_Progress = Optional[Callable[[str, int, int], object]]
# A rotation: a 3x3 matrix, a Rotation, or a spec such as "axis-angle:0,1,0,90".
_RotationLike = Union[_ArrayLike, "Rotation", str]
# An image size: N, (width, height) or "WxH".
_Size = Union[int, Tuple[int, int], str]

__version__: str
MAX_LMAX: int
UNIT_TOLERANCE: float
LAYOUTS: Tuple[str, ...]
backends: List[str]
embree_version: Optional[str]

def default_threads() -> int: ...

# ---- SH math ---------------------------------------------------------------------------------

@overload
def basis(dirs: npt.NDArray[np.float32], lmax: int, out: Optional[npt.NDArray[np.float32]] = None, threads: Optional[int] = None) -> npt.NDArray[np.float32]: ...  # type: ignore[overload-overlap]
@overload
def basis(dirs: npt.NDArray[np.float64], lmax: int, out: Optional[npt.NDArray[np.float64]] = None, threads: Optional[int] = None) -> npt.NDArray[np.float64]: ...

@final
class Rotation:
    def __new__(cls, rotation: _RotationLike, lmax: int) -> Rotation: ...
    @property
    def lmax(self) -> int: ...
    @property
    def matrix(self) -> _F64: ...
    def band(self, l: int) -> _F64: ...
    def inverse(self) -> Rotation: ...
    def apply(self, coeffs: _ArrayLike) -> _F64: ...

def rotate(coeffs: _ArrayLike, rotation: _RotationLike) -> _F64: ...
def rotation_matrix(spec: str) -> _F64: ...
def axis_angle_matrix(axis: _ArrayLike, degrees: float) -> _F64: ...
def euler_zyz_matrix(a: float, b: float, c: float) -> _F64: ...
def quaternion_matrix(q: _ArrayLike) -> _F64: ...
def window(coeffs: _ArrayLike, spec: str) -> _F64: ...
def window_factors(spec: str, lmax: int) -> _F64: ...
def dering(coeffs: _ArrayLike, family: str = "laplacian") -> Tuple[_F64, Dict[str, Any]]: ...
def sh_product(a: _ArrayLike, b: _ArrayLike, lmax: Optional[int] = None) -> _F64: ...

# ---- Irradiance and analytic lights ----------------------------------------------------------

def irradiance(radiance: _ArrayLike, lmax: int = 2) -> _F64: ...
def irradiance_quadratic_form(radiance: _ArrayLike) -> _F64: ...
def eval_quadratic(matrices: _ArrayLike, dirs: _ArrayLike) -> Union[_F64, float]: ...
def directional_light(direction: _ArrayLike, color: _ArrayLike, lmax: int) -> _F64: ...
def cone_light(direction: _ArrayLike, inner: float, outer: float, color: _ArrayLike, lmax: int) -> _F64: ...
def sphere_light(position: _ArrayLike, radius: float, color: _ArrayLike, lmax: int) -> _F64: ...
def hemisphere_light(sky: _ArrayLike, ground: _ArrayLike, lmax: int, up: Optional[_ArrayLike] = None, linear: bool = False) -> _F64: ...

# ---- Images and environment maps -------------------------------------------------------------

def read_image(path: _Path) -> _F32: ...
def write_image(path: _Path, image: _F32, exposure: float = 0.0, tonemap: str = "clamp", half: bool = False) -> None: ...
def load_map(path: Optional[_Path] = None, layout: Optional[str] = None, faces: Optional[str] = None, sanitize: bool = False) -> Tuple[_F32, str]: ...
def project(
    image: _F32,
    layout: str,
    lmax: int,
    rotation: Optional[_RotationLike] = None,
    window: Optional[str] = None,
    method: str = "auto",
    sanitize: bool = False,
    progress: _Progress = None,
    threads: Optional[int] = None,
) -> _F64: ...
def project_file(
    path: Optional[_Path],
    lmax: int,
    layout: Optional[str] = None,
    faces: Optional[str] = None,
    sanitize: bool = False,
    rotation: Optional[_RotationLike] = None,
    window: Optional[str] = None,
    method: str = "auto",
    progress: _Progress = None,
    threads: Optional[int] = None,
) -> _F64: ...
def reconstruct(coeffs: _ArrayLike, layout: str, size: _Size, window: Optional[str] = None, progress: _Progress = None, threads: Optional[int] = None) -> _F32: ...
def convert_map(
    image: _F32,
    from_layout: Optional[str],
    to_layout: str,
    size: _Size,
    supersample: int = 4,
    sanitize: bool = False,
    progress: _Progress = None,
    threads: Optional[int] = None,
) -> _F32: ...

# ---- Coefficient files and engine exports ----------------------------------------------------

def load_coeffs(path: _Path) -> Tuple[_F64, Dict[str, Any]]: ...
def save_coeffs(path: _Path, coeffs: _ArrayLike, quantity: str = "radiance", source: Optional[str] = None, **extra: Any) -> None: ...
def export(
    coeffs: _ArrayLike,
    target: str,
    quantity: str = "radiance",
    lmax: Optional[int] = None,
    name: Optional[str] = None,
    source: Optional[str] = None,
    storage: Optional[str] = None,
    prescaled: bool = False,
    wgsl_binding: Optional[Tuple[int, int]] = None,
    unity_import: Optional[str] = None,
) -> Tuple[str, List[str]]: ...
def import_export(text: str, target: str) -> _F64: ...

# ---- Meshes and PRT --------------------------------------------------------------------------

@final
class Mesh:
    def __new__(cls, positions: _F32, triangles: _U32, albedo: Optional[_F32] = None) -> Mesh: ...
    @staticmethod
    def load(path: _Path, weld: bool = False) -> Mesh: ...
    @staticmethod
    def from_bytes(data: bytes) -> Mesh: ...
    def save(self, path: _Path) -> None: ...
    def info(self, backend: Optional[str] = None) -> Dict[str, Any]: ...
    def to_bytes(self) -> bytes: ...
    def __len__(self) -> int: ...
    @property
    def positions(self) -> _F32: ...
    @property
    def normals(self) -> _F32: ...
    @property
    def triangles(self) -> _U32: ...
    @property
    def albedo(self) -> Optional[_F32]: ...
    @property
    def vertex_count(self) -> int: ...
    @property
    def triangle_count(self) -> int: ...
    @property
    def welded(self) -> bool: ...
    @property
    def normal_source(self) -> str: ...
    @property
    def bounds(self) -> Tuple[List[float], List[float]]: ...
    @property
    def hash(self) -> int: ...
    @property
    def repairs(self) -> Dict[str, Any]: ...

@final
class BakeOptions:
    def __new__(
        cls,
        lmax: int = 4,
        mode: str = "shadowed",
        samples: int = 192,
        bounces: Optional[int] = None,
        glossy: bool = False,
        glossy_samples: Optional[int] = None,
        albedo: Optional[_ArrayLike] = None,
        seed: int = 1,
        offset: Optional[float] = None,
        backend: Optional[str] = None,
        backfaces: str = "two-sided",
    ) -> BakeOptions: ...
    @property
    def lmax(self) -> int: ...
    @property
    def mode(self) -> str: ...
    @property
    def samples(self) -> int: ...
    @property
    def bounces(self) -> int: ...
    @property
    def glossy(self) -> bool: ...
    @property
    def glossy_samples(self) -> Optional[int]: ...
    @property
    def albedo(self) -> Optional[List[float]]: ...
    @property
    def seed(self) -> int: ...
    @property
    def offset(self) -> Optional[float]: ...
    @property
    def backend(self) -> str: ...
    @property
    def backfaces(self) -> str: ...

@final
class Transfer:
    @staticmethod
    def load(path: _Path) -> Transfer: ...
    @staticmethod
    def from_bytes(data: bytes) -> Transfer: ...
    def to_bytes(self) -> bytes: ...
    def save(self, path: _Path) -> None: ...
    def relight(
        self,
        light: Union[_ArrayLike, _Path],
        rotation: Optional[_RotationLike] = None,
        *,
        view: Optional[_ArrayLike] = None,
        phong: float = 32.0,
        cpca: Optional[Cpca] = None,
        threads: Optional[int] = None,
    ) -> _F32: ...
    @property
    def header(self) -> Dict[str, Any]: ...
    @property
    def lmax(self) -> int: ...
    @property
    def mode(self) -> str: ...
    @property
    def vertex_count(self) -> int: ...
    @property
    def channels(self) -> int: ...
    @property
    def mesh_hash(self) -> int: ...
    @property
    def diffuse(self) -> _F32: ...
    @property
    def back_diffuse(self) -> Optional[_F32]: ...
    @property
    def backfaces(self) -> str: ...
    @property
    def normals(self) -> _F32: ...
    @property
    def glossy(self) -> Optional[_F32]: ...
    @property
    def stats(self) -> Optional[Dict[str, Any]]: ...

def bake_prt(mesh: Mesh, options: Optional[BakeOptions] = None, *, progress: _Progress = None, threads: Optional[int] = None, **kwargs: Any) -> Transfer: ...

@final
class Relighter:
    def __new__(cls, transfer: Transfer, cpca: Optional[Cpca] = None) -> Relighter: ...
    def relight(
        self,
        light: Union[_ArrayLike, _Path],
        rotation: Optional[_RotationLike] = None,
        *,
        view: Optional[_ArrayLike] = None,
        phong: float = 32.0,
        threads: Optional[int] = None,
    ) -> _F32: ...
    @property
    def lmax(self) -> int: ...
    @property
    def vertex_count(self) -> int: ...
    @property
    def transfer(self) -> Transfer: ...

@final
class Cpca:
    @staticmethod
    def load(path: _Path) -> Cpca: ...
    @staticmethod
    def from_bytes(data: bytes) -> Cpca: ...
    def to_bytes(self) -> bytes: ...
    def save(self, path: _Path) -> None: ...
    @property
    def lmax(self) -> int: ...
    @property
    def clusters(self) -> int: ...
    @property
    def pca(self) -> int: ...
    @property
    def vertex_count(self) -> int: ...
    @property
    def glossy_channels(self) -> int: ...
    @property
    def mesh_hash(self) -> int: ...
    @property
    def relative_sq_error(self) -> float: ...
    @property
    def assignment(self) -> _U32: ...
    @property
    def weights(self) -> _F32: ...
    @property
    def cluster_matrices(self) -> _F32: ...

def compress(
    transfer: Transfer, clusters: int = 64, pca: int = 8, iterations: int = 20, *, progress: _Progress = None, threads: Optional[int] = None
) -> Cpca: ...
def compress_report(
    transfer: Transfer,
    clusters: Optional[Union[int, Sequence[int]]] = None,
    pca: Optional[Union[int, Sequence[int]]] = None,
    iterations: int = 20,
    *,
    progress: _Progress = None,
    threads: Optional[int] = None,
) -> Dict[str, Any]: ...
def export_glb(transfer: Transfer, mesh: Mesh, path: _Path, cpca: Optional[Cpca] = None) -> None: ...
def write_radiance(path: _Path, radiance: _F32, mesh: Optional[Mesh] = None, *, transfer: Optional[Transfer] = None) -> None: ...

# ---- Glossy reflection maps, rendering, comparison -------------------------------------------

@final
class Shrm:
    @staticmethod
    def load(path: _Path) -> Shrm: ...
    @staticmethod
    def from_bytes(data: bytes) -> Shrm: ...
    def to_bytes(self) -> bytes: ...
    def save(self, path: _Path) -> None: ...
    def eval(self, normals: _Floats, views: _Floats, *, threads: Optional[int] = None) -> _F32: ...
    def brute_force(
        self, map: _Path, normals: _Floats, views: _Floats, *, layout: Optional[str] = None, progress: _Progress = None, threads: Optional[int] = None
    ) -> _F32: ...
    @property
    def brdf(self) -> str: ...
    @property
    def frame(self) -> str: ...
    @property
    def lmax(self) -> int: ...
    @property
    def view_lmax(self) -> int: ...
    @property
    def rows(self) -> int: ...
    @property
    def cols(self) -> int: ...
    @property
    def channels(self) -> int: ...
    @property
    def mean_radiance(self) -> List[float]: ...
    @property
    def source(self) -> str: ...
    @property
    def estimated_error(self) -> float: ...
    @property
    def data(self) -> _F32: ...
    @property
    def build_info(self) -> Optional[Dict[str, Any]]: ...

def shrm_build(
    light: Union[_Path, _ArrayLike],
    brdf: str,
    *,
    lmax: Optional[int] = None,
    view_lmax: Optional[int] = None,
    size: Optional[int] = None,
    rotation: Optional[_RotationLike] = None,
    epsilon: float = 0.03,
    max_mib: float = 256.0,
    reference: bool = False,
    reference_env: Optional[int] = None,
    reference_view_extra: int = 6,
    layout: Optional[str] = None,
    progress: _Progress = None,
    threads: Optional[int] = None,
) -> Shrm: ...
def shrm_eval(shrm: Union[Shrm, _Path], normals: _Floats, views: _Floats, *, threads: Optional[int] = None) -> _F32: ...

@overload
def render(
    mesh: Union[Mesh, _Path],
    light: Union[_Path, _ArrayLike],
    mode: str,
    *,
    size: Optional[_Size] = None,
    camera: Optional[Union[str, Sequence[float]]] = None,
    view: Optional[str] = None,
    rotate_light: Optional[_RotationLike] = None,
    background: str = "env",
    lmax: Optional[int] = None,
    samples: Optional[int] = None,
    bounces: Optional[int] = None,
    albedo: Optional[_ArrayLike] = None,
    seed: int = 1,
    spp: Optional[int] = None,
    sampling: Optional[str] = None,
    light_lmax: Optional[int] = None,
    phong: Optional[float] = None,
    kd: Optional[float] = None,
    ks: Optional[float] = None,
    brdf: Optional[str] = None,
    shrm: Optional[Union[Shrm, _Path]] = None,
    prt: Optional[Union[Transfer, _Path]] = None,
    backend: Optional[str] = None,
    weld: bool = False,
    layout: Optional[str] = None,
    sanitize: bool = False,
    return_info: Literal[False] = False,
    progress: _Progress = None,
    threads: Optional[int] = None,
    backfaces: Optional[str] = None,
    visibility: Optional[str] = None,
) -> _F32: ...
@overload
def render(
    mesh: Union[Mesh, _Path],
    light: Union[_Path, _ArrayLike],
    mode: str,
    *,
    size: Optional[_Size] = None,
    camera: Optional[Union[str, Sequence[float]]] = None,
    view: Optional[str] = None,
    rotate_light: Optional[_RotationLike] = None,
    background: str = "env",
    lmax: Optional[int] = None,
    samples: Optional[int] = None,
    bounces: Optional[int] = None,
    albedo: Optional[_ArrayLike] = None,
    seed: int = 1,
    spp: Optional[int] = None,
    sampling: Optional[str] = None,
    light_lmax: Optional[int] = None,
    phong: Optional[float] = None,
    kd: Optional[float] = None,
    ks: Optional[float] = None,
    brdf: Optional[str] = None,
    shrm: Optional[Union[Shrm, _Path]] = None,
    prt: Optional[Union[Transfer, _Path]] = None,
    backend: Optional[str] = None,
    weld: bool = False,
    layout: Optional[str] = None,
    sanitize: bool = False,
    return_info: Literal[True],
    progress: _Progress = None,
    threads: Optional[int] = None,
    backfaces: Optional[str] = None,
    visibility: Optional[str] = None,
) -> Tuple[_F32, Dict[str, Any]]: ...
def compare(
    image: _F32, reference: _F32, *, mask: Optional[Union[str, _Path, npt.NDArray[np.bool_]]] = None, range: Optional[float] = None
) -> Tuple[_F32, Dict[str, Any]]: ...

# ---- Split-bake steps (used by shlight.distributed) ------------------------------------------

def _bake_diffuse_range(mesh: Mesh, options: BakeOptions, start: int, end: int, *, threads: Optional[int] = None, progress: _Progress = None) -> bytes: ...
def _bake_combine(mesh: Mesh, options: BakeOptions, parts: List[bytes], *, threads: Optional[int] = None, progress: _Progress = None) -> _F32: ...
def _bake_glossy_range(
    mesh: Mesh, options: BakeOptions, total_diffuse: _F32, start: int, end: int, *, threads: Optional[int] = None, progress: _Progress = None
) -> _F32: ...
def _bake_assemble(mesh: Mesh, options: BakeOptions, total_diffuse: _F32, glossy_parts: List[_F32]) -> Transfer: ...
def _bake_options_from_kwargs(kwargs: Mapping[str, Any]) -> BakeOptions: ...
