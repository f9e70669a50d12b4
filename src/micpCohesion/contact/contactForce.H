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
    Foam::contactForce

Group
    grpMicpCohesion

Description
    What a contact kernel returns: the force on i (the force on j is its
    negative; a wall takes none), the torques on i and j, and the parts of
    the normal force for diagnostics and tests.

SourceFiles
    contactForce.H

\*---------------------------------------------------------------------------*/

#ifndef contactForce_H
#define contactForce_H

#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                        Class contactForce Declaration
\*---------------------------------------------------------------------------*/

struct contactForce
{
    // Public Data

        //- Total contact force on i [N]
        vector force{Zero};

        //- Torque on i [N m]
        vector torqueI{Zero};

        //- Torque on j [N m]
        vector torqueJ{Zero};

        //- Rolling resistance torque on i (included in torqueI) [N m]
        vector rollingTorque{Zero};

        //- Tangential force on i (included in force) [N]
        vector tangentialForce{Zero};

        //- Parallel-bond force on i (included in force) [N]
        vector bondForce{Zero};

        //- Signed normal force along e_n, elastic + damping + cohesion [N]
        scalar normalForce{0};

        //- Cohesion part of normalForce (<= 0, attractive) [N]
        scalar cohesionForce{0};

        //- Did the tangential spring slide (Coulomb limit reached)?
        bool sliding{false};


    // Member Functions

        //- Set the rolling resistance torque Tr on i, and add it to the
        //  torque on i and its reaction to the torque on j
        inline void addRollingTorque(const vector& Tr)
        {
            rollingTorque = Tr;
            torqueI += Tr;
            torqueJ -= Tr;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
