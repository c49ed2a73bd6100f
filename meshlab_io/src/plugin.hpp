// SPDX-License-Identifier: BSD-3-Clause (this file; the built plugin is GPL-3, see README.md)
// The MeshLab 2020.09 IO plugin (IID vcg.meshlab.MeshIOInterface/1.0): .3ds
// and .prj in, .3ds out, through lib3dsc.  It never shows a dialog: errors
// and warnings go to MeshLab's error string and log.
#ifndef LIB3DSC_MESHLAB_PLUGIN_HPP
#define LIB3DSC_MESHLAB_PLUGIN_HPP

#include <common/interfaces.h>

#include <QObject>

class Lib3dscIOPlugin : public QObject, public MeshIOInterface {
    Q_OBJECT
    MESHLAB_PLUGIN_IID_EXPORTER(MESH_IO_INTERFACE_IID)
    Q_INTERFACES(MeshIOInterface)

public:
    QString pluginName() const override;
    QList<Format> importFormats() const override;
    QList<Format> exportFormats() const override;
    void GetExportMaskCapability(QString &format, int &capability, int &defaultBits) const override;
    // The one choice: one layer per object, a persistent setting
    // (Tools > Options) rather than a question at each open.
    void initGlobalParameterSet(QAction *, RichParameterList &globals) override;
    // The save parameter: texture file names in their 8.3 form.
    void initSaveParameter(const QString &format, MeshModel &m, RichParameterList &par) override;
    bool open(const QString &format, const QString &fileName, MeshModel &m, int &mask,
              const RichParameterList &par, vcg::CallBackPos *cb = nullptr, QWidget *parent = nullptr) override;
    bool save(const QString &format, const QString &fileName, MeshModel &m, const int mask,
              const RichParameterList &par, vcg::CallBackPos *cb = nullptr, QWidget *parent = nullptr) override;
};

#endif
