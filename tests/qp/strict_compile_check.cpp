// Compiled with -Werror and the strict warning set of the emitted code (see CMakeLists.txt):
// instantiates every function of the QP template for double and float, with and without rows
// and with and without steepest edge.
#include "dual_active_set_host.h"

template struct qp_host::QpDualActiveSet<1, 0>;
template struct qp_host::QpDualActiveSet<12, 0>;
template struct qp_host::QpDualActiveSet<12, 30>;
template struct qp_host_float::QpDualActiveSet<1, 0>;
template struct qp_host_float::QpDualActiveSet<12, 0>;
template struct qp_host_float::QpDualActiveSet<12, 30>;
template struct qp_host::QpDualActiveSet<12, 30, 40>;  // packed rows (fewer values than dense)
// Steepest edge (QpWorkspace's kSteepestEdge), with and without rows and soft rows.
template struct qp_host::QpDualActiveSet<1, 0, 1, false, true>;
template struct qp_host::QpDualActiveSet<12, 30, 360, false, true>;
template struct qp_host::QpDualActiveSet<12, 30, 360, true, true>;
template struct qp_host_float::QpDualActiveSet<12, 30, 360, false, true>;
template struct qp_host_float::QpDualActiveSet<12, 30, 360, true, true>;
template bool qp_host::qp_pack_rows<12, 30, 40>(qp_host::DenseQp<12, 30, 40>&);
template void qp_host::qp_reset<12, 30>(qp_host::QpWorkspace<12, 30>&);
template qp_host::QpStatus qp_host::qp_solve<12, 30>(const qp_host::DenseQp<12, 30>&,
                                                     const qp_host::QpSettings&,
                                                     qp_host::QpWorkspace<12, 30>&,
                                                     qp_host::QpResult<12, 30>&);
template void qp_host_float::qp_reset<12, 0>(qp_host_float::QpWorkspace<12, 0>&);
template qp_host_float::QpStatus qp_host_float::qp_solve<12, 0>(
    const qp_host_float::DenseQp<12, 0>&, const qp_host_float::QpSettings&,
    qp_host_float::QpWorkspace<12, 0>&, qp_host_float::QpResult<12, 0>&);
