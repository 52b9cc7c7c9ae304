"""PyTorch re-implementation of the reference (MeshInversion) inversion losses of
method-reference section 5, written from that description, in float64: the parity tests compare
our C++ with it, and bench/loss_torch_peer.py times it as the PyTorch CPU peer. Subsample indices
are inputs (the C++ side draws them), so both sides compare the same point subsets."""
import torch
import torch.nn.functional as F

XY_THRESHOLD, XY_K, XY_ALPHA, RGB_EPS = 0.16, 1.0, 1.0, 1.0
POINT_THRESHOLD, SUBPOOL_THRESHOLD = 0.9, 0.5


def mask2proj(mask, threshold=POINT_THRESHOLD):
    """mask (H, W) -> (N, 2) pixel-corner NDC points, y up, in torch.where (row-major) order."""
    rows, cols = torch.where(mask > threshold)
    h, w = mask.shape
    # float32, as the reference's indices / scale - 1 is (exact for power-of-two sizes).
    coords = torch.stack([cols.float() / (w / 2.0) - 1, -(rows.float() / (h / 2.0) - 1)], dim=-1)
    return coords.double()


def vtx_color(mask, image):
    """Target points and their colours image[:, row, col] (image C x H x W)."""
    rows, cols = torch.where(mask > POINT_THRESHOLD)
    return mask2proj(mask), image[:, rows, cols].t()


def grid_sample_from_vtx(points, feature_map):
    """Bilinear samples (N, C) of feature_map (C, H, W) at points, align_corners=True."""
    grid = points.clone()
    grid[:, 1] *= -1
    sampled = F.grid_sample(feature_map[None], grid[None, :, None, :].to(feature_map.dtype),
                            align_corners=True)
    return sampled[0, :, :, 0].t()


def dist_chamfer_raw(a, b):
    """Full squared-distance matrix in float64, as distChamfer_raw builds it."""
    x, y = a.double(), b.double()
    return (x * x).sum(1)[:, None] + (y * y).sum(1)[None, :] - 2 * x @ y.t()


def chamfer_texture(pred, pred_pos, target, target_pos, idx_a, idx_b, both, reverse_weight=0.0):
    """both: the feature level's (ab + ba) / 2; otherwise ab + reverse_weight * ba (the
    reference's pixel level has reverse_weight 0; ours adds the photo -> render direction)."""
    dist_c = dist_chamfer_raw(pred[idx_a], target[idx_b])
    dist_p = dist_chamfer_raw(pred_pos[idx_a], target_pos[idx_b])
    eps = 1 - (2 * XY_K * XY_THRESHOLD) ** 2
    xy_term = F.relu(torch.pow(eps + XY_K * dist_p, XY_ALPHA) - 1) + 1
    dist = xy_term * (dist_c + RGB_EPS)
    ab = dist.min(dim=1)[0].mean()
    if both:
        return (ab + dist.min(dim=0)[0].mean()) / 2
    if reverse_weight == 0:
        return ab
    return ab + reverse_weight * dist.min(dim=0)[0].mean()


def chamfer_texture_pixel(rendered, rendered_mask, target, target_mask, idx_a, idx_b,
                          reverse_weight=0.0):
    """rendered/target (3, H, W), masks (H, W); prediction -> target, plus reverse_weight times
    target -> prediction (ours)."""
    pred_pos = mask2proj(rendered_mask)
    pred = grid_sample_from_vtx(pred_pos, rendered)
    target_pos, target_colours = vtx_color(target_mask, target)
    return chamfer_texture(pred, pred_pos, target_colours, target_pos, idx_a, idx_b, both=False,
                           reverse_weight=reverse_weight)


def feature_points(features, mask):
    factor = mask.shape[-1] // features.shape[-1]
    pooled = F.avg_pool2d(mask[None, None], factor)[0, 0]
    positions = mask2proj((pooled >= SUBPOOL_THRESHOLD).to(mask.dtype))
    return positions, F.normalize(grid_sample_from_vtx(positions, features), p=2, dim=1)


def chamfer_texture_feature(rendered, rendered_mask, target, target_mask, idx_a, idx_b):
    """Feature maps (C, h, w), masks (H, W); both directions."""
    pred_pos, pred = feature_points(rendered, rendered_mask)
    target_pos, target_features = feature_points(target, target_mask)
    return chamfer_texture(pred, pred_pos, target_features, target_pos, idx_a, idx_b, both=True)


def chamfer_mask(vertices_2d, target_mask):
    dist = dist_chamfer_raw(vertices_2d, mask2proj(target_mask))
    return dist.min(dim=1)[0].mean() + dist.min(dim=0)[0].mean()


def face_adjacency(faces):
    """ff: for face f and its edge k (corner k -> k+1), the other face on that edge."""
    owner = {}
    for f, face in enumerate(faces.tolist()):
        for k in range(3):
            owner[(face[k], face[(k + 1) % 3])] = f
    ff = torch.zeros_like(faces)
    for f, face in enumerate(faces.tolist()):
        for k in range(3):
            ff[f, k] = owner[(face[(k + 1) % 3], face[k])]
    return ff


def loss_flat(vertices, faces):
    a, b, c = vertices[faces[:, 0]], vertices[faces[:, 1]], vertices[faces[:, 2]]
    normals = F.normalize(torch.cross(b - a, c - a, dim=1), dim=1)
    ff = face_adjacency(faces)
    loss = 0
    for k in range(3):
        cos = (normals * normals[ff[:, k]]).sum(dim=1)
        loss = loss + ((cos - 1) ** 2).mean()
    return loss * (faces.shape[0] / 2.0)


def latent_loss(z):
    return (z ** 2 / 2).mean()


def iou_mask_loss(soft, mask):
    intersection = (soft * mask).sum()
    return 1 - intersection / (soft + mask - soft * mask).sum()


def l1_mask_loss(soft, mask):
    return (soft - mask).abs().mean()


def l1_texture_loss(rendered, target, mask):
    """rendered/target (C, H, W), mask (H, W): mask-weighted mean absolute difference."""
    return (mask[None] * (rendered - target).abs()).sum() / (rendered.shape[0] * mask.sum())
