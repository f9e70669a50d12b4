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
    Foam::functionObjects::efaWallShearStress

Group
    grpErosionFunctionObjects

Description
    The wall shear stress on a list of wall patches of the EFA channel (the
    specimen, a window of the bottom wall) in three estimates, in Pa:

    1. field: the area average of the magnitude of the wall shear stress of
       the computed flow, obtained as OpenFOAM's wallShearStress function
       object does from the incompressible turbulence model's devReff,
       \f[
           \vec\tau_w = -\rho\, \vec n \cdot \tensor R_{eff},
           \qquad
           \tau_{field} = \frac{\sum_f |\vec S_f|\, |\vec\tau_{w,f}|}
                               {\sum_f |\vec S_f|}
       \f]
       The area average of the vector (what OpenFOAM's surfaceFieldValue
       areaAverage(wallShearStress) gives, times rho) is written as well.

    2. Moody: the EFA experiment's value (paper Eq. 1, Briaud et al. 2001),
       \f[
           \tau_{Moody} = \frac{1}{8} f \rho v^2,
           \qquad v = \frac{|\sum_{inlet} \phi|}{A_{inlet}},
           \qquad D_h = \frac{4 A_{inlet}}{P_{inlet}}
       \f]
       with f from the Moody chart (moodyChart: Colebrook-White, laminar
       below Re = 2300), Re = v D_h/nu, nu the laminar viscosity averaged on
       the inlet patch. P_inlet is the wetted perimeter: the length of the
       inlet patch's edges that it shares with wall patches (50 x 50 mm
       channel: P = 0.2 m, D_h = 0.05 m); or D_h is given.

    3. wallLaw: the area average of rho u_tau^2, with u_tau per face from the
       velocity tangential to the wall at the wall-adjacent cell centre and
       the wall distance (wallLaw: log law u/u_tau = ln(E y u_tau/nu)/kappa with
       the viscous sublayer below y+ = 11.53; with a roughness k_s > 0 and
       k_s+ >= 3.33 the fully rough law u/u_tau = ln(y/k_s)/kappa + 8.5).

    The ratios field/Moody and wallLaw/Moody, and the applied shear stress
    (the estimate the erosion curve uses, entry appliedShearStress, Moody by
    default as in the EFA experiments) are written too. The applied stress
    of each patch is also stored as the function object's result
    \<patch\>:appliedShearStress for other function objects.

    \vartable
        \tensor R_{eff} | effective (viscous + turbulent) kinematic stress
        \vec n   | patch normal, out of the domain [-]
        \rho     | fluid density [kg/m3]
        \phi     | superficial face flux [m3/s]
        f        | Darcy friction factor [-]
        k_s      | equivalent sand roughness of the walls [m]
    \endvartable

    The roughness k_s is a modelling choice: 0 (smooth, the default) for a
    flow over the channel walls; the EFA literature takes about D50/2 for
    a sand specimen (0.385 mm for Ottawa 20/30), which the user can set.

    Note: like OpenFOAM's wallShearStress, the field value uses devReff of
    the turbulence model, without the fluid volume fraction alpha of
    efaDemFoam's momentum equation: both are the same where alpha = 1 at
    the wall.

    Table postProcessing/\<name\>/\<time\>/efaWallShearStress.dat, one row
    per patch and write (master only): time, patch, v [m/s], D_h [m],
    Re [-], f [-], tauField [Pa], the vector average tauFieldAvg (x y z)
    [Pa], tauMoody [Pa], tauWallLaw [Pa], tauField/tauMoody,
    tauWallLaw/tauMoody, tauApplied [Pa].

Usage
    Example of function object specification:
    \verbatim
    efaWallShearStress1
    {
        type            efaWallShearStress;
        libs            ("liberosionFunctionObjects.so");
        writeControl    writeTime;
        patches         (bottomWindow specimen);
        inletPatch      inlet;
        roughness       0;
        appliedShearStress moody;
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property     | Description                        | Required | Default
        type         | type name: efaWallShearStress      | yes      |
        patches      | wall patches to process (names or regular expressions) | yes |
        inletPatch   | patch whose flux and area give v and D_h | no | inlet
        hydraulicDiameter | D_h [m], instead of 4A/P of the inlet | no | 4A/P
        roughness    | equivalent sand roughness k_s [m], Moody and wall law | no | 0
        appliedShearStress | moody, field or wallLaw      | no       | moody
        rho          | fluid density [kg/m3]  | no | rho of constant/transportProperties
        kappa        | von Karman constant of the wall law | no      | 0.41
        E            | log-law constant of the wall law   | no       | 9.8
        log          | write to standard output           | no       | yes
    \endtable
    and the writeFile entries (writePrecision, writeToFile, useUserTime).

See also
    Foam::functionObjects::wallShearStress
    Foam::moodyChart
    Foam::wallLaw

SourceFiles
    efaWallShearStress.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_efaWallShearStress_H
#define functionObjects_efaWallShearStress_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "Enum.H"
#include "labelList.H"
#include "scalarList.H"
#include "vectorList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                     Class efaWallShearStress Declaration
\*---------------------------------------------------------------------------*/

class efaWallShearStress
:
    public fvMeshFunctionObject,
    public writeFile
{
public:

    // Public Data Types

        //- Which estimate is the applied shear stress
        enum class appliedType
        {
            moody,
            field,
            wallLaw
        };

        //- Names of appliedType
        static const Enum<appliedType> appliedTypeNames;


private:

    // Private Data

        //- Wall patches processed
        labelList patchIDs_;

        //- Patch giving the mean velocity and the hydraulic diameter
        label inletPatchID_;

        //- Hydraulic diameter [m]
        scalar hydraulicDiameter_;

        //- Inlet area [m2]
        scalar inletArea_;

        //- Equivalent sand roughness [m]
        scalar roughness_;

        //- Fluid density [kg/m3]
        scalar rho_;

        //- Wall-law constants
        scalar kappa_;
        scalar E_;

        //- The estimate used as the applied shear stress
        appliedType applied_;

        // Results of the last execute()

            //- Mean velocity [m/s], Reynolds number, friction factor
            scalar meanVelocity_;
            scalar reynoldsNumber_;
            scalar frictionFactor_;

            //- Moody-chart shear stress [Pa]
            scalar tauMoody_;

            //- Per patch: area average of |tau_w| [Pa]
            scalarList tauField_;

            //- Per patch: area average of tau_w [Pa]
            vectorList tauFieldAvg_;

            //- Per patch: wall-law shear stress [Pa]
            scalarList tauWallLaw_;


    // Private Member Functions

        //- Wetted perimeter of a patch: the length of its edges shared
        //  with wall patches [m] (summed over processors)
        scalar wettedPerimeter(const label patchi) const;

        //- The applied shear stress of patch i of patchIDs_ [Pa]
        scalar appliedShearStress(const label i) const;

        //- No copy construct
        efaWallShearStress(const efaWallShearStress&) = delete;

        //- No copy assignment
        void operator=(const efaWallShearStress&) = delete;


protected:

    // Protected Member Functions

        //- File header information
        virtual void writeFileHeader(Ostream& os) const;


public:

    //- Runtime type information
    TypeName("efaWallShearStress");


    // Constructors

        //- Construct from Time and dictionary
        efaWallShearStress
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~efaWallShearStress() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Calculate the three estimates
        virtual bool execute();

        //- Write a table row per patch
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
