#pragma once
// The MeshLab 2020.09 filter plugin of meshinv (docs/meshlab-plugin.md): a thin adapter that turns
// MeshLab parameters and meshes into the facade's plain data (meshinv_facade.h) and back. It holds
// no algorithm, and no exception leaves it: a failure ends the filter with MeshLab's error message.
#include <common/interfaces.h>

class FilterMeshinvPlugin : public QObject, public MeshFilterInterface {
  Q_OBJECT
  MESHLAB_PLUGIN_IID_EXPORTER(MESH_FILTER_INTERFACE_IID)
  Q_INTERFACES(MeshFilterInterface)

 public:
  enum FilterId { kReconstruct, kProject };

  FilterMeshinvPlugin();

  QString pluginName() const override;
  QString filterName(FilterIDType filter) const override;
  QString filterInfo(FilterIDType filter) const override;
  FilterClass getClass(QAction* action) override;
  FILTER_ARITY filterArity(QAction* action) const override;
  int getPreConditions(QAction* action) const override;
  int getRequirements(QAction* action) override;
  int postCondition(QAction* action) const override;
  void initParameterSet(QAction* action, MeshDocument& document,
                        RichParameterList& parameters) override;
  bool applyFilter(QAction* action, MeshDocument& document, const RichParameterList& parameters,
                   vcg::CallBackPos* progress) override;

 private:
  bool reconstruct(MeshDocument& document, const RichParameterList& parameters,
                   vcg::CallBackPos* progress);
  bool project(MeshDocument& document, const RichParameterList& parameters,
               vcg::CallBackPos* progress);
};
