#include "plugin/filter_meshinv.h"

#include <vcg/complex/algorithms/update/bounding.h>
#include <vcg/complex/algorithms/update/normal.h>

#include <QFileInfo>
#include <QStringList>
#include <string>

#include "plugin/meshinv_facade.h"

namespace {

// Parameter names: the keys of saved .mlx scripts, so they never change.
constexpr char kPhoto[] = "photo";
constexpr char kMask[] = "mask";
constexpr char kModel[] = "model";
constexpr char kClass[] = "class_index";
constexpr char kCamera[] = "camera";
constexpr char kFineTuneCamera[] = "fine_tune_camera";
constexpr char kIterations[] = "iterations";
constexpr char kZCandidates[] = "z_candidates";
constexpr char kRefine[] = "refine_iterations";
constexpr char kSeed[] = "seed";
constexpr char kVgg[] = "vgg";
constexpr char kReverseTextureWeight[] = "reverse_texture_weight";
constexpr char kSubdivisionLevels[] = "subdivision_levels";
constexpr char kSubdivisionScheme[] = "subdivision_scheme";
constexpr char kTextureSize[] = "texture_size";
constexpr char kFrame[] = "frame";
// The choices of kFrame, in its enum's order (the default first).
const char* const kFrames[] = {"upright", "photo", "canonical"};
constexpr char kPrecision[] = "precision";
// The choices of kPrecision, in its enum's order (the default first).
const char* const kPrecisions[] = {"auto", "fp32", "bf16"};
constexpr char kEarlyStop[] = "early_stop";
constexpr char kTexture[] = "texture";
constexpr char kOutputFolder[] = "output_folder";
constexpr char kOutputTexture[] = "output_texture";

const QStringList kImageFiles = {"*.png", "*.jpg", "*.jpeg", "*.tif", "*.tiff", "*.exr", "*.bmp"};

std::string text(const QString& value) { return value.toStdString(); }

// The facade's progress through MeshLab's callback (which never cancels in MeshLab 2020.09).
meshinv::facade::ProgressFunction progress_function(vcg::CallBackPos* progress) {
  return [progress](int percent, const std::string& what) {
    return progress == nullptr || progress(percent, ("meshinv: " + what).c_str());
  };
}

// A new layer holding `mesh` with its wedge UVs and texture; it becomes the current one. Its
// file is `file`, the same mesh as written: MeshLab 2020.09's GUI loads the textures of a
// creation filter's layer only when the layer is (re)loaded from a file (File > Reload).
void add_layer(MeshDocument& document, const QString& label, const QString& file,
               const meshinv::facade::TexturedMesh& mesh) {
  MeshModel* layer = document.addNewMesh(file, label, true);
  CMeshO& m = layer->cm;
  const size_t vertex_count = mesh.vertices.size() / 3, face_count = mesh.faces.size() / 3;
  vcg::tri::Allocator<CMeshO>::AddVertices(m, vertex_count);
  for (size_t v = 0; v < vertex_count; ++v) {
    m.vert[v].P() =
        CMeshO::CoordType(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]);
  }
  layer->updateDataMask(MeshModel::MM_WEDGTEXCOORD);
  vcg::tri::Allocator<CMeshO>::AddFaces(m, face_count);
  for (size_t f = 0; f < face_count; ++f) {
    CFaceO& face = m.face[f];
    for (int k = 0; k < 3; ++k) {
      face.V(k) = &m.vert[size_t(mesh.faces[3 * f + k])];
      face.WT(k).U() = mesh.wedge_uvs[6 * f + 2 * k];
      face.WT(k).V() = mesh.wedge_uvs[6 * f + 2 * k + 1];
      face.WT(k).N() = 0;  // the first (only) texture
    }
  }
  m.textures.push_back(mesh.texture_path);
  vcg::tri::UpdateBounding<CMeshO>::Box(m);
  vcg::tri::UpdateNormal<CMeshO>::PerVertexNormalizedPerFaceNormalized(m);
}

// The reconstruct filter's parameters, each with its ReconstructRequest default.
void add_reconstruct_parameters(RichParameterList& parameters) {
  const meshinv::facade::ReconstructRequest defaults;
  std::string model_error;
  const std::string bundled = meshinv::facade::default_model_path(model_error);
  parameters.addParam(RichOpenFile(kPhoto, "", kImageFiles, "Photo",
                                   "The photo of the object (RGB, or RGBA with the "
                                   "silhouette in alpha)."));
  parameters.addParam(RichOpenFile(kMask, "", kImageFiles, "Mask",
                                   "The object's silhouette (white = object), the photo's "
                                   "size. Empty: the photo's alpha channel if it is not "
                                   "fully opaque, else segmented by IS-Net "
                                   "(scripts/fetch-segmenter.sh) and written as mask.png."));
  parameters.addParam(RichOpenFile(
      kModel, "", QStringList{"*.safetensors"}, "Model",
      QString::fromStdString(
          "The generator model (.safetensors). Empty: the bundled prior ($MESHINV_MODEL, "
          "then <prefix>/share/meshinv/models/, then the source tree's samples/models/); " +
          (bundled.empty() ? "none found here." : "here: " + bundled))));
  parameters.addParam(RichInt(kClass, defaults.class_index, "Class",
                              "Class index for a class-conditional model; -1: none (an "
                              "unconditional model, or class 0 of a single-class one)."));
  parameters.addParam(RichOpenFile(kCamera, "", QStringList{"*.json"}, "Camera",
                                   "Camera JSON of the 256² pre-processed crop (the "
                                   "7-vector convention). Empty: estimated from the mask."));
  parameters.addParam(RichBool(kFineTuneCamera, defaults.fine_tune_given_camera,
                               "Fine-tune the given camera",
                               "Let the optimisation move a given camera, as the reference "
                               "does with its predicted ones. Off: a given camera is kept; "
                               "one estimated from the mask is always fine-tuned."));
  parameters.addParam(RichString(kIterations, QString::fromStdString(defaults.iterations),
                                 "Iterations per stage",
                                 "Optimisation iterations of each stage, 1 to 4 "
                                 "comma-separated counts (the reference: 50,50,50,50)."));
  parameters.addParam(RichInt(kZCandidates, defaults.init_samples, "z candidates",
                              "Random latent codes scored to start from (the reference: "
                              "500)."));
  parameters.addParam(RichInt(kRefine, defaults.refine_iterations, "Shape refinement",
                              "Iterations refining the shape past the prior after the "
                              "latent stages (0: none, the paper's method)."));
  parameters.addParam(RichInt(kSeed, int(defaults.seed), "Seed",
                              "Seed of the z candidates and the Chamfer subsampling."));
  parameters.addParam(RichOpenFile(kVgg, "", QStringList{"*.safetensors"}, "VGG weights",
                                   "VGG-19 weights from tools/convert_vgg.py: adds the "
                                   "feature-level texture term. Empty: off."));
  parameters.addParam(RichFloat(kReverseTextureWeight, float(defaults.reverse_texture_weight),
                                "Reverse texture weight",
                                "Weight of the photo → render pixel texture direction "
                                "(ours); 0: off, the reference's objective."));
  parameters.addParam(RichInt(kSubdivisionLevels, defaults.subdivision_levels,
                              "Subdivision levels",
                              "Subdivisions of the output mesh, UVs kept (0 to 3)."));
  parameters.addParam(RichEnum(kSubdivisionScheme, 0, QStringList{"Loop", "sqrt3"},
                               "Subdivision scheme",
                               "Loop: x4 faces per level; sqrt3: x3 faces per level."));
  parameters.addParam(RichInt(kTextureSize, defaults.texture_size, "Texture size",
                              "Side of the written texture in pixels; 0: 512 for the photo "
                              "texture (which needs an even size), the model's otherwise."));
  parameters.addParam(RichEnum(kTexture, defaults.photo_texture ? 0 : 1,
                               QStringList{"photo", "generated"}, "Texture",
                               "photo: the photo's colours where seen, mirrored where only "
                               "the mirror side is seen, the model's colour-matched texture "
                               "elsewhere; generated: the model's texture only."));
  parameters.addParam(RichEnum(kFrame, 0, QStringList{kFrames[0], kFrames[1], kFrames[2]},
                               "Mesh frame",
                               "upright: y up, front +z; photo: the solved camera's view; "
                               "canonical: the model's own (cars: z up)."));
  parameters.addParam(RichEnum(kPrecision, 0,
                               QStringList{kPrecisions[0], kPrecisions[1], kPrecisions[2]},
                               "Products precision",
                               "The generator's convolution products: bf16 (AVX512_BF16 "
                               "CPUs) or fp32; auto: bf16 where the CPU has it. The rest "
                               "is fp32."));
  parameters.addParam(RichBool(kEarlyStop, defaults.early_stop, "Early stop",
                               "End a stage once its loss stops moving; off: every stage "
                               "runs all its iterations, the reference's schedule."));
  parameters.addParam(RichString(kOutputFolder, "", "Output folder",
                                 "Where mesh, texture and report are written. Empty: "
                                 "<photo folder>/<photo name>_meshinv."));
}

// The project filter's parameters, each with its ProjectRequest default.
void add_project_parameters(RichParameterList& parameters) {
  const meshinv::facade::ProjectRequest defaults;
  parameters.addParam(RichOpenFile(kPhoto, "", kImageFiles, "Photo",
                                   "The photo to project (RGB, or RGBA with the "
                                   "silhouette in alpha)."));
  parameters.addParam(RichOpenFile(kMask, "", kImageFiles, "Mask",
                                   "The object's silhouette (white = object), the photo's "
                                   "size. Empty: the photo's alpha channel if it is not "
                                   "fully opaque, else segmented by IS-Net "
                                   "(scripts/fetch-segmenter.sh)."));
  parameters.addParam(RichOpenFile(kCamera, "", QStringList{"*.json"}, "Camera",
                                   "Camera JSON (the 7-vector convention) that maps this "
                                   "mesh onto the photo's NDC."));
  parameters.addParam(RichInt(kTextureSize, defaults.texture_size, "Texture size",
                              "Side of the projected texture in pixels."));
  parameters.addParam(RichString(kOutputTexture, "", "Output texture",
                                 "PNG file to write. Empty: <photo folder>/<photo "
                                 "name>_projected.png."));
}

}  // namespace

FilterMeshinvPlugin::FilterMeshinvPlugin() {
  typeList = {kReconstruct, kProject};
  for (FilterIDType filter : typeList) actionList.push_back(new QAction(filterName(filter), this));
}

QString FilterMeshinvPlugin::pluginName() const { return "FilterMeshinv"; }

QString FilterMeshinvPlugin::filterName(FilterIDType filter) const {
  switch (filter) {
    case kReconstruct:
      return "MeshInversion: reconstruct textured mesh from photo";
    case kProject:
      return "MeshInversion: project photo onto mesh (pseudo-GT texture)";
  }
  return QString();
}

QString FilterMeshinvPlugin::filterInfo(FilterIDType filter) const {
  switch (filter) {
    case kReconstruct:
      return "Fits a pre-trained textured-mesh GAN (ConvMesh) to one photo and its silhouette "
             "by GAN inversion, on the CPU, and adds the result as a new layer with per-wedge "
             "UVs and its texture. Every output of <code>meshinv reconstruct</code> (report.json, "
             "turntable, overlay, loss curves, mesh.obj/.ply) is written to the output folder; "
             "the report's key figures go to the log.<br><br>"
             "See: <i>Junzhe Zhang, Daxuan Ren, Zhongang Cai, Chai Kiat Yeo, Bo Dai, Chen Change "
             "Loy</i><br><b>\"Monocular 3D Object Reconstruction with GAN Inversion\"</b><br>"
             "ECCV 2022.";
    case kProject:
      return "Projects a photo through its camera onto the current mesh's texture atlas (the "
             "mesh needs per-wedge UVs): each texel whose surface point faces the camera, is "
             "not occluded (Embree ray casts) and falls inside the mask takes the photo's colour "
             "(alpha 255); all others get alpha 0. This is the partial pseudo-ground-truth "
             "texture of <code>meshinv pseudogt</code> for one image. The RGBA texture is "
             "written as a PNG and becomes the mesh's texture.";
  }
  return QString();
}

MeshFilterInterface::FilterClass FilterMeshinvPlugin::getClass(QAction* action) {
  switch (ID(action)) {
    case kReconstruct:
      // Exactly MeshCreation: the GUI compares the class for equality to enable a filter with no
      // mesh open (an or-ed class stays greyed out).
      return MeshCreation;
    case kProject:
      return Texture;
  }
  return Texture;  // never Generic: MeshLab's plugin manager refuses it
}

MeshFilterInterface::FILTER_ARITY FilterMeshinvPlugin::filterArity(QAction* action) const {
  switch (ID(action)) {
    case kReconstruct:
      return NONE;
    case kProject:
      return SINGLE_MESH;
  }
  return NONE;
}

int FilterMeshinvPlugin::getPreConditions(QAction* action) const {
  // Wedge UVs are checked by the filter itself, for a message that says what to do.
  return ID(action) == kProject ? int(MeshModel::MM_FACENUMBER) : int(MeshModel::MM_NONE);
}

int FilterMeshinvPlugin::getRequirements(QAction*) { return MeshModel::MM_NONE; }

int FilterMeshinvPlugin::postCondition(QAction* action) const {
  switch (ID(action)) {
    case kReconstruct:
      return MeshModel::MM_NONE;  // a new layer; the current one is untouched
    case kProject:
      return MeshModel::MM_WEDGTEXCOORD;  // every wedge now points to the new texture
  }
  return MeshModel::MM_NONE;
}

void FilterMeshinvPlugin::initParameterSet(QAction* action, MeshDocument&,
                                           RichParameterList& parameters) {
  switch (ID(action)) {
    case kReconstruct:
      add_reconstruct_parameters(parameters);
      break;
    case kProject:
      add_project_parameters(parameters);
      break;
  }
}

bool FilterMeshinvPlugin::applyFilter(QAction* action, MeshDocument& document,
                                      const RichParameterList& parameters,
                                      vcg::CallBackPos* progress) {
  errorMessage.clear();
  try {
    switch (ID(action)) {
      case kReconstruct:
        if (reconstruct(document, parameters, progress)) return true;
        break;
      case kProject:
        if (project(document, parameters, progress)) return true;
        break;
    }
  } catch (const std::exception& error) {
    errorMessage = QString("MeshInversion: ") + error.what();
  } catch (...) {
    errorMessage = "MeshInversion: unexpected error";
  }
  if (errorMessage.isEmpty()) errorMessage = "MeshInversion: unknown filter";
  // meshlabserver prints the log, not errorMessage: the message goes to both.
  Log(GLLogStream::WARNING, errorMessage.toStdString());
  return false;
}

bool FilterMeshinvPlugin::reconstruct(MeshDocument& document, const RichParameterList& parameters,
                                      vcg::CallBackPos* progress) {
  meshinv::facade::ReconstructRequest request;
  request.photo = text(parameters.getOpenFileName(kPhoto));
  request.mask = text(parameters.getOpenFileName(kMask));
  request.model = text(parameters.getOpenFileName(kModel));
  request.class_index = parameters.getInt(kClass);
  request.camera = text(parameters.getOpenFileName(kCamera));
  request.fine_tune_given_camera = parameters.getBool(kFineTuneCamera);
  request.iterations = text(parameters.getString(kIterations));
  request.init_samples = parameters.getInt(kZCandidates);
  request.refine_iterations = parameters.getInt(kRefine);
  request.seed = parameters.getInt(kSeed);
  request.vgg = text(parameters.getOpenFileName(kVgg));
  request.reverse_texture_weight = parameters.getFloat(kReverseTextureWeight);
  request.subdivision_levels = parameters.getInt(kSubdivisionLevels);
  request.sqrt3_subdivision = parameters.getEnum(kSubdivisionScheme) == 1;
  request.texture_size = parameters.getInt(kTextureSize);
  request.frame = kFrames[parameters.getEnum(kFrame)];
  request.photo_texture = parameters.getEnum(kTexture) == 0;
  request.precision = kPrecisions[parameters.getEnum(kPrecision)];
  request.early_stop = parameters.getBool(kEarlyStop);
  request.output_folder = text(parameters.getString(kOutputFolder));

  const meshinv::facade::ReconstructResult result =
      meshinv::facade::reconstruct_textured_mesh(request, progress_function(progress));
  if (!result.ok()) {
    errorMessage = QString::fromStdString("MeshInversion: " + result.error);
    return false;
  }
  add_layer(document,
            QFileInfo(parameters.getOpenFileName(kPhoto)).completeBaseName() + " (meshinv)",
            QString::fromStdString(result.mesh_file), result.mesh);
  for (const std::string& line : result.summary) Log(line);
  return true;
}

bool FilterMeshinvPlugin::project(MeshDocument& document, const RichParameterList& parameters,
                                  vcg::CallBackPos* progress) {
  MeshModel* layer = document.mm();
  if (layer == nullptr || layer->cm.fn == 0) {
    errorMessage = "MeshInversion: the current layer has no faces to project onto";
    return false;
  }
  if (!layer->hasDataMask(MeshModel::MM_WEDGTEXCOORD)) {
    errorMessage =
        "MeshInversion: the current mesh has no per-wedge texture coordinates (wedge UVs): "
        "parametrize it first (e.g. Filters > Texture > Parametrization: Trivial Per-Triangle) "
        "or load a mesh that has them";
    return false;
  }
  CMeshO& m = layer->cm;
  meshinv::facade::ProjectRequest request;
  // Deleted elements stay in vcg's vectors until compacted: number the live vertices only.
  std::vector<int> index(m.vert.size(), -1);
  for (size_t v = 0; v < m.vert.size(); ++v) {
    if (m.vert[v].IsD()) continue;
    index[v] = int(request.mesh.vertices.size() / 3);
    for (int c = 0; c < 3; ++c) request.mesh.vertices.push_back(float(m.vert[v].P()[c]));
  }
  for (const CFaceO& face : m.face) {
    if (face.IsD()) continue;
    for (int k = 0; k < 3; ++k) {
      request.mesh.faces.push_back(index[size_t(vcg::tri::Index(m, face.cV(k)))]);
      request.mesh.wedge_uvs.push_back(face.cWT(k).U());
      request.mesh.wedge_uvs.push_back(face.cWT(k).V());
    }
  }
  request.photo = text(parameters.getOpenFileName(kPhoto));
  request.mask = text(parameters.getOpenFileName(kMask));
  request.camera = text(parameters.getOpenFileName(kCamera));
  request.texture_size = parameters.getInt(kTextureSize);
  request.output_texture = text(parameters.getString(kOutputTexture));

  const meshinv::facade::ProjectResult result =
      meshinv::facade::project_photo_onto_mesh(request, progress_function(progress));
  if (!result.ok()) {
    errorMessage = QString::fromStdString("MeshInversion: " + result.error);
    return false;
  }
  m.textures = {result.texture_path};
  for (CFaceO& face : m.face) {
    if (face.IsD()) continue;
    for (int k = 0; k < 3; ++k) face.WT(k).N() = 0;
  }
  for (const std::string& line : result.summary) Log(line);
  return true;
}
