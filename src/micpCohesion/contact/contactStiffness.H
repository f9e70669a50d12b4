/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | efaDemFoam: CFD-DEM of the Erosion Function
   \\    /   O peration     | Apparatus, built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of efaDemFoam, distributed under the terms of the GNU
    General Public License version 3 or later (see LICENSE), as OpenFOAM.

Class
    Foam::contactStiffness

Group
    grpMicpCohesion

Description
    The stiffness and damping coefficients a normal contact model computes
    for one contact and one time step, which the tangential and rolling
    models then use (as LIGGGHTS' sidata.kn, kt, gamman, gammat).

SourceFiles
    contactStiffness.H

\*---------------------------------------------------------------------------*/

#ifndef contactStiffness_H
#define contactStiffness_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                       Class contactStiffness Declaration
\*---------------------------------------------------------------------------*/

struct contactStiffness
{
    // Public Data

        //- Normal stiffness k_n: F_n,elastic = k_n d_n [N/m]
        scalar kn;

        //- Tangential stiffness k_t [N/m]
        scalar kt;

        //- Normal damping coefficient gamma_n [kg/s]
        scalar gamman;

        //- Tangential damping coefficient gamma_t [kg/s]
        scalar gammat;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
