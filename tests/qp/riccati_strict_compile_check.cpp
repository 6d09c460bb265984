// Compiled with -Werror and the strict warning set of the emitted code (see CMakeLists.txt):
// instantiates every function of the Riccati interior-point template for double and float, with
// and without rows, terminal rows and shared slacks.
#include "riccati_interior_point_host.h"

template struct ocp_host::ocp::OcpInteriorPoint<1, 1, 1, 0, 0, 0>;
template struct ocp_host::ocp::OcpInteriorPoint<10, 4, 2, 3, 2, 2>;
template struct ocp_host::ocp::OcpInteriorPoint<25, 8, 2, 4, 0, 1>;
template struct ocp_host_float::ocp::OcpInteriorPoint<1, 1, 1, 0, 0, 0>;
template struct ocp_host_float::ocp::OcpInteriorPoint<10, 4, 2, 3, 2, 2>;
template ocp_host::ocp::OcpStatus ocp_host::ocp::ocp_solve<10, 4, 2, 3, 2, 2>(
    const ocp_host::ocp::Ocp<10, 4, 2, 3, 2, 2>&, const ocp_host::ocp::OcpSettings&,
    ocp_host::ocp::OcpWorkspace<10, 4, 2, 3, 2, 2>&, ocp_host::ocp::OcpResult<10, 4, 2, 3, 2, 2>&);
template ocp_host_float::ocp::OcpStatus ocp_host_float::ocp::ocp_solve<3, 2, 1, 0, 1, 0>(
    const ocp_host_float::ocp::Ocp<3, 2, 1, 0, 1, 0>&, const ocp_host_float::ocp::OcpSettings&,
    ocp_host_float::ocp::OcpWorkspace<3, 2, 1, 0, 1, 0>&, ocp_host_float::ocp::OcpResult<3, 2, 1, 0, 1, 0>&);
