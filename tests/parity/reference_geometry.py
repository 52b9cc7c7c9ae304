"""PyTorch re-implementation of the reference (ConvMesh MeshTemplate) geometry conventions of
method-reference sections 1 and 3, written from that description: the parity tests compare our
C++ with it, and bench/geometry_torch_peer.py times it as the PyTorch CPU peer."""
import torch
import torch.nn.functional as F


def circpad(x, amount):
    return torch.cat([x[..., -amount:], x, x[..., :amount]], dim=-1)


def qrot(q, v):
    qvec = q[..., 1:].expand_as(v)
    uv = torch.cross(qvec, v, dim=-1)
    uuv = torch.cross(qvec, uv, dim=-1)
    return v + 2 * (q[..., :1] * uv + uuv)


def project(camera, vertices, normalize_quaternion=False):
    """camera = [s, tx, ty, qw, qx, qy, qz]; returns NDC after the (1, -1, -1) flip."""
    q = camera[3:] / camera[3:].norm() if normalize_quaternion else camera[3:]
    cam = qrot(q[None], camera[0] * vertices) + torch.stack([camera[1], camera[2], camera[1] * 0])
    return cam * torch.tensor([1.0, -1.0, -1.0], dtype=vertices.dtype)


def sample_texture(texture, uvs):
    """The fragment shader's lookup: u' = (u + 1/2W)/((W+1)/W) on the circpadded texture."""
    width = texture.shape[-1]
    u_prime = (uvs[:, 0] + 1 / (2 * width)) / ((width + 1) / width)
    grid = torch.stack([2 * u_prime - 1, -(2 * uvs[:, 1] - 1)], dim=-1)
    return F.grid_sample(circpad(texture[None], 1), grid[None, None].to(texture.dtype),
                         mode="bilinear", align_corners=True)[0, :, 0].t()


def symmetrize_texture(half):
    n = half.shape[-1]
    flipped = torch.flip(half, dims=[-1])
    return torch.cat([flipped[..., n // 2:], half, flipped[..., : n // 2]], dim=-1)


def adjust_poles(half):
    adjusted = half.clone()
    adjusted[..., 0, :] = half[..., 0, :].mean(dim=-1, keepdim=True)
    adjusted[..., -1, :] = half[..., -1, :].mean(dim=-1, keepdim=True)
    return adjusted


class ReferenceTemplate:
    """What the reference precomputes once per template (topology grid, symmetry, local frames),
    and its per-call mesh map -> vertices."""

    def __init__(self, vertices, faces, face_uvs, uvs, rings, map_width=32):
        dtype = vertices.dtype
        self.v0 = vertices
        n = vertices.shape[0]
        # Topology map: mean of corner UVs scaled by (32, rings), u == 32 wrapped to 0.
        scale = torch.tensor([32.0, float(rings)], dtype=dtype)
        scaled = uvs[face_uvs] * scale
        scaled[..., 0] = torch.where(scaled[..., 0] >= 32 - 1e-6, torch.zeros_like(scaled[..., 0]),
                                     scaled[..., 0])
        total = torch.zeros(n, 2, dtype=dtype).index_add_(0, faces.reshape(-1), scaled.reshape(-1, 2))
        count = torch.zeros(n, dtype=dtype).index_add_(0, faces.reshape(-1),
                                                       torch.ones(faces.numel(), dtype=dtype))
        topo = total / count[:, None] / scale
        grid = torch.stack([2 * topo[:, 0] - 1, -(2 * topo[:, 1] - 1)], dim=-1)
        # Symmetry split.
        self.neg = torch.nonzero(vertices[:, 0] < -1e-4)[:, 0]
        zero = torch.nonzero(vertices[:, 0].abs() < 1e-4)[:, 0]
        mirrored = vertices[self.neg] * torch.tensor([-1.0, 1.0, 1.0], dtype=dtype)
        self.pos = torch.cdist(mirrored, vertices).argmin(dim=1)
        self.nonneg = torch.cat([self.pos, zero])
        # Grid x remapped for the one-column circular padding.
        delta, expansion = 1 / (2 * map_width), (map_width + 1) / map_width
        g = grid[self.nonneg].clone()
        g[:, 0] = (g[:, 0] + 1 + 2 * delta - expansion) / expansion
        self.grid = g[None, None]
        # Local frames; t = b = 0 at the poles (lowest and highest vertex).
        normal = F.normalize(vertices, dim=1)
        up = torch.tensor([[0.0, 1.0, 0.0]], dtype=dtype).expand_as(normal)
        tangent = F.normalize(torch.cross(normal, up, dim=1), dim=1)
        tangent[[vertices[:, 1].argmin().item(), vertices[:, 1].argmax().item()]] = 0
        bitangent = torch.cross(normal, tangent, dim=1)
        self.frames = torch.stack([normal, tangent, bitangent], dim=1)[self.nonneg]
        self.mask = torch.ones(len(self.nonneg), 3, dtype=dtype)
        self.mask[len(self.pos):, 0] = 0
        self.flip_x = torch.tensor([-1.0, 1.0, 1.0], dtype=dtype)

    def vertices(self, mesh_map):
        sampled = F.grid_sample(circpad(mesh_map[None], 1), self.grid, mode="bilinear",
                                align_corners=True)[0, :, 0].t()
        displacement_nonneg = (sampled[:, :, None] * self.frames).sum(dim=1) * self.mask
        displacement = torch.zeros_like(self.v0)
        displacement = displacement.index_copy(0, self.nonneg, displacement_nonneg)
        displacement = displacement.index_copy(0, self.neg, displacement_nonneg[: len(self.pos)] * self.flip_x)
        return self.v0 + displacement
